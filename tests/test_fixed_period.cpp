// The fixed-period loop (ictl::step with a zero-order hold, ictl::simulate_sampled) converges to
// the continuous formulation (ClosedLoop + RK4) as the period dt -> 0, with the order the hold and
// the forward-Euler update of the controller state give: one.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "ictl/sim/sampled.hpp"

namespace {

constexpr double kDuration = 1.0;

// Joint positions every 1 ms, continuous formulation (RK4, h = 1e-5 s).
template <class Loop>
std::vector<Eigen::VectorXd> continuous(const Loop& loop, const typename Loop::State& X0) {
  std::vector<Eigen::VectorXd> q;
  ictl::SimulationSettings set;
  set.step = 1e-5;
  set.duration = kDuration;
  ictl::simulate(loop, X0, set, [&](double, const typename Loop::State& X) {
    q.push_back(X.template head<Loop::N>());
  });
  return q;
}

// The same, run by a loop of period dt (plant integrated with RK4 at dt / substeps <= 1e-5 s).
template <class Loop>
std::vector<Eigen::VectorXd> sampled(const Loop& loop, const typename Loop::State& X0, double dt) {
  std::vector<Eigen::VectorXd> q;
  ictl::SampledSettings set;
  set.period = dt;
  set.substeps = static_cast<int>(std::ceil(dt / 1e-5 - 1e-9));
  set.duration = kDuration;
  ictl::simulate_sampled(loop, X0, set,
                         [&](const auto& sample) { q.push_back(sample.measurement.q); });
  return q;
}

double max_distance(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    d = std::max(d, (a[k] - b[k]).norm());
  }
  return d;
}

template <class Loop>
void expect_first_order(const Loop& loop, const typename Loop::State& X0,
                        const std::vector<double>& periods, const char* name) {
  const auto ref = continuous(loop, X0);
  std::vector<double> err;
  err.reserve(periods.size());
  for (double dt : periods) {
    err.push_back(max_distance(sampled(loop, X0, dt), ref));
  }
  for (std::size_t i = 0; i < periods.size(); ++i) {
    std::printf("%s: dt = %.3g s, max |q - q_continuous| = %.3g rad", name, periods[i], err[i]);
    if (i > 0) {
      std::printf(", observed order %.2f",
                  std::log(err[i - 1] / err[i]) / std::log(periods[i - 1] / periods[i]));
    }
    std::printf("\n");
  }
  for (std::size_t i = 1; i < periods.size(); ++i) {
    const double order = std::log(err[i - 1] / err[i]) / std::log(periods[i - 1] / periods[i]);
    EXPECT_NEAR(order, 1.0, 0.25) << name << " between dt = " << periods[i - 1] << " and "
                                  << periods[i];
  }
  EXPECT_LT(err.back(), err.front());
}

TEST(FixedPeriod, AdaptiveImpedanceLoopConvergesToTheContinuousLaw) {
  // [AI] Test 1 with every paper gain, friction in the plant; the paper's Gamma_d needs >= 5 kHz.
  ictl::scenarios::with_loop(
      ictl::scenarios::impedance_t1_lissajous(), [](const auto& loop, const auto& X0) {
        expect_first_order(loop, X0, {2e-4, 1e-4, 5e-5, 2.5e-5}, "impedance_t1_lissajous");
      });
}

TEST(FixedPeriod, SaturatingStiffnessLoopConvergesToTheContinuousLaw) {
  // [SS] Test 1 on ROTRADI: contact, saturations and no controller state (the hold alone).
  ictl::scenarios::with_loop(
      ictl::scenarios::stiffness_t1_rotradi(), [](const auto& loop, const auto& X0) {
        expect_first_order(loop, X0, {1e-3, 5e-4, 2.5e-4, 1.25e-4}, "stiffness_t1_rotradi");
      });
}

TEST(FixedPeriod, StepIsEvaluatePlusOneEulerStepOfTheState) {
  const auto s = ictl::scenarios::impedance_t2_ring();
  using Arm = ictl::TwoLinkArm<double>;
  using Law = ictl::AdaptiveImpedanceController<Arm>;
  const Law law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                Law::Options::unclipped());
  ictl::Measurement<double, 2, 2> m;
  m.q = Eigen::Vector2d(0.2, 0.9);
  m.qd = Eigen::Vector2d(0.1, -0.3);
  m.x = Eigen::Vector2d(0.5, -0.64);
  m.fe = Eigen::Vector2d(1.0, 0.5);
  const ictl::TaskReference<double, 2> ref;
  auto state = law.initial_state(m);
  const auto before = state;
  const auto out = ictl::step(law, m, ref, state, 1e-3);
  const auto direct = law.evaluate(m, ref, before);
  EXPECT_EQ(out.u, direct.u);
  EXPECT_LT((state - (before + 1e-3 * direct.state_dot)).norm(), 1e-15);
  static_assert(noexcept(ictl::step(law, m, ref, state, 1e-3)), "step must be noexcept");
}

}  // namespace
