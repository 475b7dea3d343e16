// [AI] Tests 1 and 2 as reproduced (paper gains, Section 5 friction in the plant, filtered
// acceleration, step 2e-5 s, 10 s): the behaviour the paper reports, with thresholds set from the
// measured runs (numbers in each test) and the reason for each margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "ictl/scenarios/impedance.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using ictl::scenarios::ImpedanceScenario;

struct Sample {
  double t;
  Vec2 x, xd, xi, fe;
  Eigen::Matrix<double, 5, 1> thd;
  Vec2 thk;
  bool ok;
};

// Each scenario is simulated once per test binary.
const std::vector<Sample>& trace(const ImpedanceScenario& s) {
  static std::map<std::string, std::vector<Sample>> cache;
  auto it = cache.find(s.name);
  if (it != cache.end()) {
    return it->second;
  }
  std::vector<Sample> out;
  ictl::scenarios::run(s, [&](const auto& /*loop*/, const auto& sig) {
    out.push_back({sig.t, sig.measurement.x, sig.reference.x, sig.output.xi, sig.measurement.fe,
                   sig.controller_state.theta_d_hat(), sig.controller_state.theta_k_hat(),
                   sig.output.status == ictl::ControlStatus::ok});
  });
  return cache.emplace(s.name, std::move(out)).first->second;
}

template <class F>
double max_over(const std::vector<Sample>& tr, double t0, double t1, F f) {
  double m = -INFINITY;
  for (const auto& s : tr) {
    if (s.t >= t0 && s.t <= t1) {
      m = std::max(m, f(s));
    }
  }
  return m;
}

const ImpedanceScenario& t1() {
  static const auto s = ictl::scenarios::impedance_t1_lissajous();
  return s;
}
const ImpedanceScenario& t2() {
  static const auto s = ictl::scenarios::impedance_t2_ring_phased();
  return s;
}
const ImpedanceScenario& t2_printed() {
  static const auto s = ictl::scenarios::impedance_t2_ring();
  return s;
}

TEST(ImpedanceTest1, RunsTheWholeTenSecondsWithoutAFault) {
  const auto& tr = trace(t1());
  ASSERT_EQ(tr.size(), 10001u);
  for (const auto& s : tr) {
    ASSERT_TRUE(s.ok) << "t = " << s.t;
  }
}

TEST(ImpedanceTest1, ImpedanceErrorSettlesInAFewMillimetres) {
  // Paper: "the error components tend to a neighborhood of zero as a result of the estimation of
  // accelerations". Measured: 0.11 m at t = 0, max 3.4 mm over [1, 10] s, 2.5 mm over the last
  // second. 5 mm bounds the neighbourhood with 50% margin, 20x below the initial error.
  const auto& tr = trace(t1());
  const double e = max_over(tr, 1.0, 10.0, [](const Sample& s) { return s.xi.norm(); });
  std::printf("max |xi~| over [1, 10] s = %.3g m\n", e);
  EXPECT_LT(e, 5e-3);
  EXPECT_GT(tr.front().xi.norm(), 0.1);
}

TEST(ImpedanceTest1, KinematicEstimatesConvergeToTheLinkLengths) {
  // Paper: "the kinematic parameters converge to values close to the real ones, regardless of the
  // initial conditions" (0.5, 0.6). Measured: within 9e-13 m of 0.45 m from t = 1 s on; 1 mm is
  // the "close to" of the text.
  const auto& tr = trace(t1());
  const double e = max_over(tr, 1.0, 10.0, [](const Sample& s) {
    return (s.thk - ictl::TwoLinkArm<double>::table1_kinematics()).cwiseAbs().maxCoeff();
  });
  std::printf("max |theta_k^ - theta_k| over [1, 10] s = %.3g m\n", e);
  EXPECT_LT(e, 1e-3);
}

// "Bounded" on a finite run: after the first second, each dynamic estimate stays within
// 5 max(|theta_di|, 1) of the true value (the estimates converge to values that depend on the
// initial conditions, not to the true ones). Measured worst cases in the test bodies.
void expect_dynamic_estimates_bounded(const std::vector<Sample>& tr) {
  const auto truth = ictl::TwoLinkArm<double>::table1_dynamics();
  for (int i = 0; i < 5; ++i) {
    const double band = 5 * std::max(std::abs(truth(i)), 1.0);
    const double e =
        max_over(tr, 1.0, 10.0, [&](const Sample& s) { return std::abs(s.thd(i) - truth(i)); });
    std::printf("theta_d%d: max |theta_d^ - theta_d| after 1 s = %.3g (band %.3g)\n", i + 1, e,
                band);
    EXPECT_LT(e, band) << "theta_d" << i + 1;
  }
  for (const auto& s : tr) {
    ASSERT_TRUE(s.thd.allFinite() && s.thk.allFinite());
  }
}

TEST(ImpedanceTest1, DynamicEstimatesStayBounded) {
  // Measured: theta_d1 swings to 60 in the first 0.2 s (Gamma_d1 = 2000 against the 11 cm initial
  // error), then |theta_d^ - theta_d| <= 4.6, 0.06, 1.4, 7.9, 1.5.
  expect_dynamic_estimates_bounded(trace(t1()));
}

TEST(ImpedanceTest2, ContactIsKeptAfterTheFirstImpact) {
  // Paper: "the robot end effector remains in contact with the surface during the whole movement".
  // Measured: the start on the wall at rest bounces for 33 ms in all during the first 0.1 s (last
  // free sample at 98 ms); from then on f_e > 0 at every sample for 9.9 s.
  const auto& tr = trace(t2());
  double last_free = -1;
  for (const auto& s : tr) {
    if (s.fe.norm() == 0) {
      last_free = s.t;
    }
  }
  std::printf("last sample without contact: t = %.3f s\n", last_free);
  EXPECT_LT(last_free, 0.1);
}

TEST(ImpedanceTest2, ContactForceIsContinuous) {
  // Measured: |f_e| in [1.38, 2.44] N after 1 s, largest change between 1 ms samples 0.34 N during
  // the impact and 0.038 N after 1 s. A loss of contact would jump by the whole force (> 1.3 N).
  const auto& tr = trace(t2());
  double jump = 0, fmin = INFINITY;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    if (tr[k].t < 1.0) {
      continue;
    }
    jump = std::max(jump, (tr[k].fe - tr[k - 1].fe).norm());
    fmin = std::min(fmin, tr[k].fe.norm());
  }
  std::printf("after 1 s: min |f_e| = %.3g N, max change per ms = %.3g N\n", fmin, jump);
  EXPECT_LT(jump, 0.2);
  EXPECT_GT(fmin, 1.0);
}

TEST(ImpedanceTest2, EndEffectorFollowsTheRingNotThePath) {
  // The wall (rho_e = 0.24 m) stops the end effector 1 cm short of the path (rho = 0.25 m).
  // Equilibrium of (10)-(11) on the wall: K_d (rho - r) = k_e (r - rho_e), r - rho_e = 0.29 mm.
  // Measured: | ||x - x_o|| - rho_e | <= 0.49 mm after 1 s; tracking error about 1 cm.
  const auto& tr = trace(t2());
  const Vec2 xo(0.5, -0.4);
  const double dev =
      max_over(tr, 1.0, 10.0, [&](const Sample& s) { return std::abs((s.x - xo).norm() - 0.24); });
  const double track = max_over(tr, 5.0, 10.0, [](const Sample& s) { return (s.xd - s.x).norm(); });
  std::printf("max radial deviation from the ring = %.3g m, tracking error = %.3g m\n", dev, track);
  EXPECT_LT(dev, 1e-3);
  EXPECT_GT(track, 8e-3);
}

TEST(ImpedanceTest2, ImpedanceErrorGoesToZeroWhileTheTrackingErrorCannot) {
  // Paper: tracking error != 0 (the wall), impedance error -> 0. Measured over the last 5 s:
  // max |xi~| = 0.87 mm against max |x_d - x| = 10 mm (ratio 0.087), and max |xi~| falls from
  // 1.4 mm over [1, 5] s. Checked: ratio < 0.15 and still falling.
  const auto& tr = trace(t2());
  const double xi_late = max_over(tr, 5.0, 10.0, [](const Sample& s) { return s.xi.norm(); });
  const double xi_mid = max_over(tr, 1.0, 5.0, [](const Sample& s) { return s.xi.norm(); });
  const double track = max_over(tr, 5.0, 10.0, [](const Sample& s) { return (s.xd - s.x).norm(); });
  std::printf("max |xi~|: %.3g m over [1, 5] s, %.3g m over [5, 10] s; tracking %.3g m\n", xi_mid,
              xi_late, track);
  EXPECT_LT(xi_late, 0.15 * track);
  EXPECT_LT(xi_late, xi_mid);
}

TEST(ImpedanceTest2, DynamicEstimatesStayBounded) {
  // Measured: |theta_d^ - theta_d| <= 5.3, 0.06, 0.38, 8.5, 0.58 after 1 s.
  expect_dynamic_estimates_bounded(trace(t2()));
}

TEST(ImpedanceTest2AsPrinted, RegainsContactWithinASecondAndKeepsIt) {
  // (41) as printed starts x_d a quarter turn from x(0): the arm leaves the wall and returns.
  // Measured: no contact until t = 0.888 s, then f_e > 0 at every sample; |xi~| <= 2.5 mm after 1
  // s.
  const auto& tr = trace(t2_printed());
  double last_free = -1;
  for (const auto& s : tr) {
    if (s.fe.norm() == 0) {
      last_free = s.t;
    }
  }
  const double xi = max_over(tr, 2.0, 10.0, [](const Sample& s) { return s.xi.norm(); });
  std::printf("last sample without contact: t = %.3f s; max |xi~| over [2, 10] s = %.3g m\n",
              last_free, xi);
  EXPECT_GT(last_free, 0.5);
  EXPECT_LT(last_free, 1.0);
  EXPECT_LT(xi, 4e-3);
}

}  // namespace
