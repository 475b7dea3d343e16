// Stability of the adaptive impedance loop along simulated trajectories, under the assumptions of
// the proof of Proposition 1: true qdd fed back, no friction, exact measurements.
//
// The proof differentiates V of (31) taking d/dt xi~ = zeta^, which holds only when J^ qd = xd,
// i.e. with exact kinematic parameters. So:
//  - with theta_k^ = theta_k (free motion keeps it there), V must not increase: (32) gives
//    dV/dt = -xi~^T grad U_P - zeta^T (K_D - M_d) zeta^ <= 0;
//  - with theta_k^ != theta_k, dV/dt has one more term, delta^T [K_D xi~ + M_d zeta^ + grad U_P]
//  with
//    delta = d/dt xi~ - zeta^ = (J^ - J) qd; the test checks that V follows that balance.
// A copy of the law with a sign flipped in (17), resp. (18), must fail each check.
//
// Feeding the true qdd closes an algebraic loop through delta_M (25): the plant needs
// (M - M^ + M0^) qdd = ..., which the paper's Gamma_d makes singular within 50 ms when the arm
// starts at rest 11 cm off the path. The runs therefore start on the path with the path's velocity
// (the matrix then stays well conditioned with the paper's gains, det ratio >= 0.83), and the
// kinematic-uncertainty run uses Gamma_d / 10 (det ratio >= 0.12).
#include <gtest/gtest.h>

#include <Eigen/LU>  // inverse of the 2 x 2 Jacobian
#include <algorithm>
#include <cmath>

#include "ictl/scenarios/impedance.hpp"

namespace {

using Arm = ictl::TwoLinkArm<double>;
using Vec2 = Arm::TaskVector;
using Pd = ictl::PdPotential<double, 2>;
using Law = ictl::AdaptiveImpedanceController<Arm>;

enum class Flip { none, theta_d, theta_k };

// The law, or the law with the sign of one adaptation law flipped.
template <Flip F>
struct Mutant : Law {
  using Law::Law;
  Output evaluate(const MeasurementType& m, const Reference& r, const State& s) const noexcept {
    Output o = Law::evaluate(m, r, s);
    if (F == Flip::theta_d) {
      o.state_dot.theta_d_hat() *= -1.0;
    }
    if (F == Flip::theta_k) {
      o.state_dot.theta_k_hat() *= -1.0;
    }
    return o;
  }
};

struct Trace {
  double V0 = 0;
  double max_increase = 0;            ///< largest V(t_k+1) - V(t_k)
  double max_balance_error = 0;       ///< max_k |V(t_k) - V(0) - integral of the dV/dt balance|
  double max_omitted_term = 0;        ///< max |delta^T [K_D xi~ + M_d zeta^ + grad U]|
  double max_paper_rate = -INFINITY;  ///< max of (32)'s dV/dt
  bool diverged = false;
};

// Test 1 (Lissajous, free motion) in the proof's loop, started on the path, logged at every step.
template <Flip F>
Trace run(const ictl::scenarios::ImpedanceScenario& s, double duration, double h) {
  using Ctrl = Mutant<F>;
  using Traj = ictl::LissajousPath<double>;
  using Loop = ictl::ClosedLoop<Arm, Ctrl, ictl::FreeSpace<double, 2>, Traj>;
  const Arm plant(Arm::table1_kinematics(), Arm::table1_dynamics(), Arm::Friction());
  const Ctrl ctrl(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                  ictl::AccelerationSource::measured, Ctrl::Options::unclipped());
  const Traj traj(s.x_o, s.rho, s.omega_a, s.omega_b);
  typename Loop::Options opt;
  opt.measured_acceleration = true;
  const Loop loop(plant, ctrl, {}, traj, opt);

  const auto r0 = traj.at(0.0);
  const Vec2 q0 = *Arm::inverse_kinematics(r0.x, Arm::table1_kinematics(), ictl::Elbow::positive);
  const Vec2 qd0 = plant.jacobian(Arm::workspace(q0)).inverse() * r0.xd;

  ictl::SimulationSettings set;
  set.step = h;
  set.duration = duration;
  set.log_period = h;
  Trace tr;
  double V_prev = NAN, integral = 0;
  double rate_1 = NAN, rate_2 = NAN;  // rates one and two steps back
  long k = 0;
  const auto& g = s.gains;
  auto observe = [&](double t, const typename Loop::State& X) {
    const auto sig = loop.signals(t, X);
    const double V = ctrl.lyapunov(sig.output, sig.controller_state, plant.dynamic_parameters(),
                                   plant.kinematic_parameters());
    const Vec2& xi = sig.output.xi;
    const Vec2& zeta = sig.output.zeta;
    const Vec2 grad = s.K_P.cwiseProduct(xi);
    const auto& c = sig.controller_state;
    const Vec2 ek = plant.kinematic_parameters() - Vec2(c.theta_k_hat());
    const Eigen::Matrix2d Wk = c.W_k();
    const Vec2 Wek = Wk * ek;
    const double paper_rate = -xi.dot(grad) - zeta.dot((g.K_D - g.M_d).cwiseProduct(zeta)) -
                              Wek.dot(g.Lambda_k.cwiseProduct(Wek));  // (32)
    const auto ws = Arm::workspace(sig.measurement.q);
    const Vec2 delta =
        (Arm::jacobian(ws, c.theta_k_hat()) - plant.jacobian(ws)) * sig.measurement.qd;
    const double omitted = delta.dot(g.K_D.cwiseProduct(xi) + g.M_d.cwiseProduct(zeta) + grad);
    const double rate = paper_rate + omitted;
    if (k == 0) {
      tr.V0 = V;
    } else {
      tr.max_increase = std::max(tr.max_increase, V - V_prev);
    }
    if (k >= 2 && k % 2 == 0) {  // Simpson's rule over each pair of steps
      integral += h / 3.0 * (rate_2 + 4.0 * rate_1 + rate);
      tr.max_balance_error = std::max(tr.max_balance_error, std::abs(V - tr.V0 - integral));
    }
    tr.max_omitted_term = std::max(tr.max_omitted_term, std::abs(omitted));
    tr.max_paper_rate = std::max(tr.max_paper_rate, paper_rate);
    V_prev = V;
    rate_2 = rate_1;
    rate_1 = rate;
    ++k;
  };
  try {
    ictl::simulate(loop, loop.initial_state(q0, qd0), set, observe);
  } catch (const ictl::SimulationDiverged&) {
    tr.diverged = true;  // the errors gathered up to the divergence stay as they are
  }
  return tr;
}

ictl::scenarios::ImpedanceScenario exact_kinematics() {
  auto s = ictl::scenarios::impedance_t1_lissajous();  // every gain of [AI] Test 1
  s.theta_k0 = Arm::table1_kinematics();
  return s;
}

ictl::scenarios::ImpedanceScenario uncertain_kinematics() {
  auto s = ictl::scenarios::impedance_t1_lissajous();  // theta_k^(0) = (0.5, 0.6)
  s.gains.Gamma_d /= 10.0;
  return s;
}

// RK4 at h = 1e-4 s: V is evaluated at step boundaries, where its local error is O(h^5) of the
// closed loop's fastest rates. Measured: the largest step-to-step increase of V is exactly 0 with
// the law, while one flipped sign in (17) raises V by 2.7e-4 in one step and to 2.8 V(0) overall.
constexpr double kStep = 1e-4;
constexpr double kIncreaseTolerance = 1e-9;  // relative to V(0)

TEST(Lyapunov, VDoesNotIncreaseWithExactKinematics) {
  const Trace tr = run<Flip::none>(exact_kinematics(), 5.0, kStep);
  std::printf("V(0) = %.6g, largest step increase of V = %.3g\n", tr.V0, tr.max_increase);
  EXPECT_FALSE(tr.diverged);
  EXPECT_LE(tr.max_increase, kIncreaseTolerance * tr.V0);
  EXPECT_LE(tr.max_omitted_term, 1e-9);  // theta_k^ stays at theta_k in free motion
}

TEST(Lyapunov, FlippedSignInAdaptationLaw17IsCaught) {
  const Trace tr = run<Flip::theta_d>(exact_kinematics(), 5.0, kStep);
  std::printf("flipped (17): largest step increase of V = %.3g (V(0) = %.6g)\n", tr.max_increase,
              tr.V0);
  EXPECT_GT(tr.max_increase, kIncreaseTolerance * tr.V0);
}

// The balance dV/dt = (32) + omitted term, integrated by Simpson's rule on the step grid, error
// O(h^4). Measured with the law over 2 s: 3.8e-7 at h = 1e-4, 2.3e-8 at 5e-5, 1.4e-9 at 2.5e-5
// (V(0) = 7.24, so the balance holds to 5e-8 of V); the tolerance leaves a factor 5.
constexpr double kBalanceTolerance = 2e-6;

TEST(Lyapunov, VFollowsItsBalanceWithKinematicUncertainty) {
  const Trace tr = run<Flip::none>(uncertain_kinematics(), 2.0, kStep);
  std::printf(
      "V(0) = %.6g, balance error = %.3g, largest omitted term = %.3g, largest step increase = "
      "%.3g\n",
      tr.V0, tr.max_balance_error, tr.max_omitted_term, tr.max_increase);
  EXPECT_FALSE(tr.diverged);
  EXPECT_LE(tr.max_balance_error, kBalanceTolerance);
  EXPECT_LE(tr.max_paper_rate, 1e-12);   // the terms of (32) alone are never positive
  EXPECT_GT(tr.max_omitted_term, 1e-3);  // the term the proof drops is really there
}

TEST(Lyapunov, FlippedSignInAdaptationLaw18IsCaught) {
  const Trace tr =
      run<Flip::theta_k>(uncertain_kinematics(), 0.05, kStep);  // long before it diverges
  std::printf("flipped (18): balance error = %.3g%s\n", tr.max_balance_error,
              tr.diverged ? " (then the run diverged)" : "");
  EXPECT_GT(tr.max_balance_error, kBalanceTolerance);
}

}  // namespace
