// [SS] Tests 1-3 as reproduced: no actuator saturation in any scenario, the equilibrium (26)-(27)
// at the end of Test 1, V of (29) non-increasing along Test 1 (and a sign flip caught), Test 3a
// finite through its near-singular start, Test 2's errors as the paper reports them.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "ictl/scenarios/stiffness.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using ictl::scenarios::StiffnessScenario;

struct Sample {
  double t;
  Vec3 q, qd, u, tau, x, xd, xbar, fe, sP;
  double V, detJ;
  bool ok;
};

// The law with the sign of its damping term flipped: -s_D(K_D (-xd)) = +s_D(K_D xd). The damping
// uses only xd = J qd, so feeding it -qd flips exactly that term (g(q) and s_P do not see qd).
template <class Base>
struct FlippedDamping : Base {
  using Base::Base;
  typename Base::Output evaluate(const typename Base::MeasurementType& m,
                                 const typename Base::Reference& r,
                                 const typename Base::State& s) const noexcept {
    typename Base::MeasurementType flipped = m;
    flipped.qd = -m.qd;
    return Base::evaluate(flipped, r, s);
  }
};

template <bool Flip = false>
std::vector<Sample> simulate(const StiffnessScenario& s) {
  std::vector<Sample> out;
  auto observe = [&](const auto& loop, const auto& sig) {
    const auto& ctrl = loop.controller();
    const auto t = loop.plant().workspace(sig.measurement.q);
    const double V =
        ctrl.lyapunov(sig.measurement, sig.reference, sig.output, loop.environment());  // (29)
    const Vec3 sP = ctrl.proportional_action(sig.output.xbar);
    const Vec3 qd = sig.measurement.qd;
    out.push_back({sig.t, sig.measurement.q, qd, sig.output.u, sig.tau, sig.measurement.x,
                   sig.reference.x, sig.output.xbar, sig.measurement.fe, sP, V,
                   loop.plant().jacobian(t).determinant(),
                   sig.output.status == ictl::ControlStatus::ok});
  };
  if (Flip) {
    ictl::scenarios::run<FlippedDamping>(s, observe);
  } else {
    ictl::scenarios::run(s, observe);
  }
  return out;
}

const std::vector<Sample>& trace(const StiffnessScenario& s) {
  static std::map<std::string, std::vector<Sample>> cache;
  auto it = cache.find(s.name);
  if (it == cache.end()) {
    it = cache.emplace(s.name, simulate(s)).first;
  }
  return it->second;
}

std::vector<StiffnessScenario> all() {
  return {ictl::scenarios::stiffness_t1_rotradi(),  ictl::scenarios::stiffness_t1_scara(),
          ictl::scenarios::stiffness_t2_rotradi(),  ictl::scenarios::stiffness_t2_scara(),
          ictl::scenarios::stiffness_t3a_rotradi(), ictl::scenarios::stiffness_t3b_rotradi()};
}

TEST(StiffnessScenarios, TorquesStayBelowTheLimitsAndTheActuatorsNeverSaturate) {
  // The paper's claim, |tau_i(t)| < T_i, in every scenario. The paper's gains meet (22) only in the
  // Remark 2 reading, so this is not guaranteed by the design: it is what the runs show.
  for (const auto& s : all()) {
    const auto& tr = trace(s);
    double margin = INFINITY;
    int joint = 0;
    double when = 0;
    for (const auto& k : tr) {
      ASSERT_TRUE(k.ok) << s.name << " t = " << k.t;
      ASSERT_EQ(k.tau, k.u) << s.name << ": the plant's saturation engaged at t = " << k.t;
      for (int i = 0; i < 3; ++i) {
        if (s.T(i) - std::abs(k.u(i)) < margin) {
          margin = s.T(i) - std::abs(k.u(i));
          joint = i + 1;
          when = k.t;
        }
      }
    }
    std::printf("%-22s smallest margin T_i - |u_i| = %.4g (joint %d, t = %.3f s)\n", s.name.c_str(),
                margin, joint, when);
    EXPECT_GT(margin, 0.0) << s.name;
  }
}

TEST(StiffnessTest1, RotradiEndsAtTheEquilibrium26) {
  // (26): at rest f_e = -s_P(K_P xbar). Measured at t = 5 s: |f_e + s_P(K_P xbar)| = 4.7e-6 N with
  // |f_e| = 39 N, |qd| < 1e-6; xbar equals the xbar* of (27) solved from the contact model.
  const auto s = ictl::scenarios::stiffness_t1_rotradi();
  const auto& end = trace(s).back();
  const double residual = (end.fe + end.sP).norm();
  std::printf("t = %.1f s: |f_e| = %.4g N, |f_e + s_P(K_P xbar)| = %.3g N, |qd| = %.3g\n", end.t,
              end.fe.norm(), residual, end.qd.norm());
  EXPECT_LT(residual, 1e-3 * end.fe.norm());
  EXPECT_GT(end.fe.norm(), 10.0);  // really in contact
  const ictl::PlaneSurface<double, 3> plane(s.plane_point, s.plane_normal, s.k_e);
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  typename ictl::SaturatingStiffnessController<ictl::Rotradi<>>::Gains g;
  g.K_P = s.K_P;
  g.K_D = s.K_D;
  g.T = s.T;
  g.rule = s.rule;
  const ictl::SaturatingStiffnessController<ictl::Rotradi<>> law(
      ictl::Rotradi<>(), g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
      {SatD(3), SatD(3), SatD(32)});
  const Vec3 xbar_star = law.equilibrium(plane, s.desired);
  std::printf("xbar* of (27) = (%.5g, %.5g, %.5g) m, end xbar = (%.5g, %.5g, %.5g) m\n",
              xbar_star(0), xbar_star(1), xbar_star(2), end.xbar(0), end.xbar(1), end.xbar(2));
  EXPECT_LT((end.xbar - xbar_star).norm(), 1e-6);
}

TEST(StiffnessTest1, ScaraRestsWhereTheResidualTorqueIsInsideItsFrictionBand) {
  // With Coulomb friction (26) holds only up to the friction band: the joint torque
  // J^T (f_e + s_P(K_P xbar)) that is left must lie within the Coulomb levels (6.571, 1.008, 0.7).
  // Measured: residual force 1.93 N, joint 1 held by stiction.
  const auto s = ictl::scenarios::stiffness_t1_scara();
  const auto& end = trace(s).back();
  const ictl::Scara<> scara;
  const Vec3 tau_res = scara.jacobian(scara.workspace(end.q)).transpose() * (end.fe + end.sP);
  std::printf("residual joint torque = (%.3g, %.3g, %.3g), |qd| = %.3g\n", tau_res(0), tau_res(1),
              tau_res(2), end.qd.norm());
  EXPECT_LT(end.qd.norm(), 1e-3);
  const Vec3 levels(6.571, 1.008, 0.7);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(tau_res(i)), levels(i) + 1e-6) << "joint " << i + 1;
  }
}

// Along Test 1 (constant x_d) dV/dt = -xd^T s_d - qd^T F qd <= 0 (31). RK4 at 1e-4 s: measured
// largest increase between 1 ms samples 3.3e-16 (V(0) = 2.16 J), i.e. round-off; the contact's
// switching is the only non-smooth part. A flipped sign of the damping term raises V by 0.245.
constexpr double kVIncrease = 1e-9;

double largest_increase(const std::vector<Sample>& tr) {
  double m = 0;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    m = std::max(m, tr[k].V - tr[k - 1].V);
  }
  return m;
}

TEST(StiffnessTest1, LyapunovFunctionDoesNotIncrease) {
  for (const auto& s :
       {ictl::scenarios::stiffness_t1_rotradi(), ictl::scenarios::stiffness_t1_scara()}) {
    const auto& tr = trace(s);
    std::printf("%s: V(0) = %.4g, V(end) = %.3g, largest increase %.3g\n", s.name.c_str(),
                tr.front().V, tr.back().V, largest_increase(tr));
    EXPECT_LE(largest_increase(tr), kVIncrease) << s.name;
  }
  // ROTRADI (viscous friction only) reaches the equilibrium, where V = 0; the SCARA's Coulomb
  // friction stops it short of it (measured V(end) = 2.5e-3 of V(0) = 1.28).
  const auto& rot = trace(ictl::scenarios::stiffness_t1_rotradi());
  EXPECT_LT(rot.back().V, 1e-9 * rot.front().V);
}

TEST(StiffnessTest1, FlippedSignInTheLawIsCaught) {
  const auto tr = simulate<true>(ictl::scenarios::stiffness_t1_rotradi());
  std::printf("flipped damping: largest increase of V = %.3g\n", largest_increase(tr));
  EXPECT_GT(largest_increase(tr), kVIncrease);
}

TEST(StiffnessTest2, ErrorsAsThePaperDescribes) {
  // Paper (Fig. 9): x and y errors tend to zero; z tends to the difference between z_d and the
  // surface. Measured on ROTRADI: |x - x_d|, |y - y_d| <= 0.36 mm after the first segment, and
  // z - z_d = 0.0396 m = (z_e - z_d) - penetration (0.0446 m - 5 mm).
  const auto s = ictl::scenarios::stiffness_t2_rotradi();
  const auto& tr = trace(s);
  double lateral = 0;
  for (const auto& k : tr) {
    if (k.t >= 1.0) {
      lateral = std::max(lateral, k.xbar.head<2>().cwiseAbs().maxCoeff());
    }
  }
  const double gap = s.plane_point(2) - s.waypoints.back()(2);  // z_e - z_d
  const double depth = tr.back().fe.norm() / s.k_e;
  std::printf(
      "max lateral error after 1 s = %.3g m; z - z_d = %.4g m, z_e - z_d - depth = %.4g m\n",
      lateral, tr.back().xbar(2), gap - depth);
  EXPECT_LT(lateral, 1e-3);
  EXPECT_NEAR(tr.back().xbar(2), gap - depth, 1e-4);
  for (const auto& k : tr) {
    if (k.t >= 1.0) {
      ASSERT_GT(k.fe.norm(), 0.0) << "contact lost at t = " << k.t;
    }
  }
}

TEST(StiffnessTest2, TheHoldEndsAtRestAtTheEquilibrium26) {
  // When x_d reaches its last waypoint the arm still moves, and f_e + s_P(K_P xbar) is the
  // damping force (measured 2.12 N at |qd| = 0.053 rad/s); after the 2 s hold it is at rest and
  // (26) holds (measured 1.4e-3 N at |qd| = 8.9e-6 rad/s, Test 3b 1.7e-3 N).
  for (const auto& s :
       {ictl::scenarios::stiffness_t2_rotradi(), ictl::scenarios::stiffness_t3b_rotradi()}) {
    const auto& tr = trace(s);
    ASSERT_GE(s.duration - s.path_end(), 1.0) << s.name;
    const auto at_end_of_path =
        std::find_if(tr.begin(), tr.end(), [&](const Sample& k) { return k.t >= s.path_end(); });
    ASSERT_NE(at_end_of_path, tr.end());
    EXPECT_GT(at_end_of_path->qd.norm(), 1e-2) << s.name;
    EXPECT_GT((at_end_of_path->fe + at_end_of_path->sP).norm(), 1.0) << s.name;
    const Sample& rest = tr.back();
    std::printf("%s: at %.0f s |qd| = %.3g, residual %.3g N; at %.0f s |qd| = %.3g, %.3g N\n",
                s.name.c_str(), at_end_of_path->t, at_end_of_path->qd.norm(),
                (at_end_of_path->fe + at_end_of_path->sP).norm(), rest.t, rest.qd.norm(),
                (rest.fe + rest.sP).norm());
    EXPECT_LT(rest.qd.norm(), 1e-4) << s.name;
    EXPECT_LT((rest.fe + rest.sP).norm(), 1e-2) << s.name;
  }
}

TEST(StiffnessTest3a, StaysFiniteAndBoundedThroughTheNearSingularStart) {
  // q(0) = [-5, 55, -85] deg, |det J| = 0.029 (0.16 at best). Measured: |det J| >= 0.027 along the
  // run, lateral position errors <= 1.7 mm after the first second (0.36 mm in Test 2, away from the
  // singularity), torques within the limits (test above).
  const auto& tr = trace(ictl::scenarios::stiffness_t3a_rotradi());
  double det_min = INFINITY, lateral = 0;
  for (const auto& k : tr) {
    ASSERT_TRUE(k.u.allFinite() && k.x.allFinite() && k.qd.allFinite()) << "t = " << k.t;
    det_min = std::min(det_min, std::abs(k.detJ));
    if (k.t >= 1.0) {
      lateral = std::max(lateral, k.xbar.head<2>().cwiseAbs().maxCoeff());
    }
  }
  std::printf("min |det J| = %.3g, max lateral error after 1 s = %.3g m\n", det_min, lateral);
  EXPECT_LT(lateral, 5e-3);
  EXPECT_LT(std::abs(tr.front().detJ), 0.03);
}

}  // namespace
