// The adaptive impedance law of [AI]: the closed loop it produces is (28a) of the proof, its
// filters are the transfer functions of (5), (11) and Section 5, and every gain condition is
// enforced.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/environment/free_space.hpp"
#include "ictl/models/two_link_arm.hpp"
#include "ictl/scenarios/impedance.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/rk4.hpp"

namespace {

using Arm = ictl::TwoLinkArm<double>;
using Controller = ictl::AdaptiveImpedanceController<Arm>;
using Vec2 = Arm::TaskVector;
using Pd = ictl::PdPotential<double, 2>;

// A reference that holds a fixed sample, so a test can place the loop at any instant it draws.
struct FixedReference {
  ictl::TaskReference<double, 2> r;
  ictl::TaskReference<double, 2> at(double /*t*/) const { return r; }
};

// A constant measured contact force, so (28a) is checked with f_e != 0 and Phi_e in play.
struct ConstantForce {
  Vec2 f;
  Vec2 force(const Vec2& /*x*/, const Vec2& /*xd*/) const { return f; }
};

Controller paper_controller(ictl::AccelerationSource src = ictl::AccelerationSource::filtered) {
  const auto s = ictl::scenarios::impedance_t2_ring();
  return Controller(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0, src,
                    Controller::Options::unclipped());
}

TEST(AdaptiveImpedance, ClosedLoopIsEquation28a) {
  // With the true qdd fed back, plant (7) and law (16)-(19), (25) must give
  //   d/dt zeta^ = Phi_d theta_d~ + Phi_e theta_k~ - M_d^-1 [grad U_P + K_D zeta^]          (28a)
  // with d/dt zeta^ = xdd_d - (J^ qdd + d/dt(J^) qd) - xdd_fe. Checked at random states and
  // estimates.
  const auto s = ictl::scenarios::impedance_t2_ring();
  const Controller ctrl = paper_controller(ictl::AccelerationSource::measured);
  const Arm plant(Arm::table1_kinematics(), Arm::table1_dynamics(), Arm::Friction());
  std::mt19937 gen(11);
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
  };

  int skipped = 0;
  for (int k = 0; k < 500; ++k) {
    FixedReference ref;
    ref.r.x = Vec2(u(0.2, 0.7), u(-0.7, -0.2));
    ref.r.xd = Vec2(u(-1, 1), u(-1, 1));
    ref.r.xdd = Vec2(u(-5, 5), u(-5, 5));
    const Vec2 fe(u(-20, 20), u(-20, 20));
    using Loop = ictl::ClosedLoop<Arm, Controller, ConstantForce, FixedReference>;
    Loop::Options opt;
    opt.measured_acceleration = true;
    const Loop loop(plant, ctrl, ConstantForce{fe}, ref, opt);

    Loop::State X;
    X.setZero();
    X.head<2>() = Vec2(u(-1.5, 1.5), u(0.3, 2.8));  // away from sin q2 = 0
    X.segment<2>(2) = Vec2(u(-2, 2), u(-2, 2));
    Controller::State c;
    c.theta_d_hat() = s.theta_d0 + 0.2 * Arm::DynParams::Random();
    c.theta_k_hat() = Arm::KinParams(u(0.4, 0.6), u(0.4, 0.6));
    c.x_fe() = Vec2(u(-0.01, 0.01), u(-0.01, 0.01));
    c.xd_fe() = Vec2(u(-0.1, 0.1), u(-0.1, 0.1));
    c.w() = Vec2::Random();
    c.W_k() = Eigen::Matrix2d::Random();
    X.tail<Controller::kStateSize>() = c;

    const auto sig = loop.signals(0.0, X);
    if (sig.measurement.qdd.cwiseAbs().maxCoeff() > 1e5) {
      // The random estimates made (M - M^ + M0^) nearly singular: the algebraic loop's qdd is
      // beyond any physical reading and the law rejects it as a fault. Not a sample of (28a).
      ++skipped;
      continue;
    }
    ASSERT_EQ(sig.output.status, ictl::ControlStatus::ok);
    const auto t = Arm::workspace(sig.measurement.q);
    const Vec2 qd = sig.measurement.qd;
    const Arm::KinParams thk = c.theta_k_hat();
    const Arm::DynParams thd = c.theta_d_hat();
    const Arm::Jacobian Jh = Arm::jacobian(t, thk);
    const Vec2 thk_dot = sig.output.state_dot.theta_k_hat();
    const Vec2 xdd_hat = Jh * sig.qdd + Arm::jacobian_dot_qdot(t, qd, thk) +
                         Arm::kinematic_regressor(t, qd) * thk_dot;
    const Vec2 xdd_fe = sig.output.state_dot.xd_fe();
    const Vec2 zeta_dot = ref.r.xdd - xdd_hat - xdd_fe;

    const Eigen::Matrix2d JM0inv = Jh * Arm::inertia(t, s.theta_d0).inverse();
    const Vec2 rhs =
        JM0inv * Arm::dynamic_regressor(t, qd, sig.qdd) * (Arm::table1_dynamics() - thd) +
        JM0inv * Arm::contact_regressor(t, fe) * (Arm::table1_kinematics() - thk) -
        s.gains.M_d.cwiseInverse().cwiseProduct(s.K_P.cwiseProduct(sig.output.xi) +
                                                s.gains.K_D.cwiseProduct(sig.output.zeta));
    EXPECT_LT((zeta_dot - rhs).norm(), 1e-9 * (1 + rhs.norm())) << "sample " << k;
  }
  EXPECT_LT(skipped, 50) << "too few samples of (28a)";  // measured: 27 of 500 skipped
}

TEST(AdaptiveImpedance, FiltersHaveTheirTransferFunctions) {
  // Constant inputs: after many time constants x_fe -> K_d^-1 f_e (11), alpha -> 0 for constant qd,
  // and z = lambda (x - w) -> xd (5) for x moving at constant speed. Integrated with RK4 on the
  // state derivative the controller reports.
  const Controller ctrl = paper_controller();
  const auto& g = ctrl.gains();
  Controller::MeasurementType m;
  m.q = Vec2(0.2, 1.0);
  m.qd = Vec2(0.3, -0.2);
  m.fe = Vec2(3.0, -1.5);
  const Vec2 x0(0.5, -0.5), xdot(0.1, 0.05);
  m.x = x0;
  Controller::State s = ctrl.initial_state(m);
  EXPECT_EQ(ctrl.evaluate(m, {}, s).qdd_used, Vec2::Zero());  // alpha(0) = 0
  auto f = [&](double t, const Controller::State& st) {
    Controller::MeasurementType mt = m;
    mt.x = x0 + t * xdot;
    return Controller::State(ctrl.evaluate(mt, {}, st).state_dot);
  };
  const double h = 1e-3;
  for (int k = 0; k < 4000; ++k) {
    s = ictl::rk4_step(f, k * h, s, h);  // 4 s
  }
  m.x = x0 + 4.0 * xdot;
  EXPECT_LT((Vec2(s.x_fe()) - g.K_d.cwiseInverse().cwiseProduct(m.fe)).norm(), 1e-6);
  EXPECT_LT((g.lambda * (m.x - Vec2(s.w())) - xdot).norm(), 1e-9);
  EXPECT_LT(ctrl.evaluate(m, {}, s).qdd_used.norm(), 1e-9);
}

// --- Construction checks: every condition the paper puts on the gains ---------------------------

struct BadGain {
  const char* what;
  std::function<void(ictl::scenarios::ImpedanceScenario&)> spoil;
  const char* message;  // part of the exception text
};

class RejectsInvalidGains : public ::testing::TestWithParam<BadGain> {};

TEST_P(RejectsInvalidGains, WithAMessageNamingTheCondition) {
  auto s = ictl::scenarios::impedance_t2_ring();
  GetParam().spoil(s);
  try {
    const Controller c(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                       Controller::Options::unclipped());
    FAIL() << GetParam().what << " was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos)
        << "message was: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllConditions, RejectsInvalidGains,
    ::testing::Values(
        BadGain{"M_d <= 0", [](auto& s) { s.gains.M_d(1) = 0; },
                "M_d must be a positive definite diagonal matrix, but M_d(2,2) = 0"},
        BadGain{"B_d < 0", [](auto& s) { s.gains.B_d(0) = -1; },
                "B_d must be a positive definite diagonal matrix"},
        BadGain{"K_d <= 0", [](auto& s) { s.gains.K_d(0) = 0; }, "K_d must be a positive definite"},
        BadGain{"K_D <= 0", [](auto& s) { s.gains.K_D(1) = -5; },
                "K_D must be a positive definite"},
        BadGain{"Gamma_d <= 0", [](auto& s) { s.gains.Gamma_d(3) = 0; },
                "Gamma_d must be a positive definite diagonal matrix, but Gamma_d(4,4) = 0"},
        BadGain{"Gamma_k <= 0", [](auto& s) { s.gains.Gamma_k(0) = -1; },
                "Gamma_k must be a positive definite"},
        BadGain{"Lambda_k <= 0", [](auto& s) { s.gains.Lambda_k(0) = 0; },
                "Lambda_k must be a positive definite"},
        BadGain{"K_D NaN", [](auto& s) { s.gains.K_D(0) = NAN; }, "K_D[1] = nan must be finite"},
        BadGain{"lambda <= 0", [](auto& s) { s.gains.lambda = 0; }, "lambda = 0 must be > 0"},
        BadGain{"lambda_a <= 0", [](auto& s) { s.gains.lambda_a = -0.1; },
                "lambda_a = -0.1 must be > 0"},
        BadGain{"lambda_a inf", [](auto& s) { s.gains.lambda_a = INFINITY; },
                "lambda_a = inf must be finite"},
        BadGain{"(12) underdamped filter", [](auto& s) { s.gains.B_d(1) = 30; },
                "condition (12) b_di >= sqrt(4 k_di m_di) fails for i = 2: b_d2 = 30 < sqrt(4 * "
                "150 * 2) = 34.64"},
        BadGain{"(20) K_D below M_d", [](auto& s) { s.gains.K_D = Vec2(2000, 1.5); },
                "condition (20) min_i k_Di > max_i m_di fails: min k_D = 1.5 <= max m_d = 2"},
        BadGain{"(20) K_D equal to M_d", [](auto& s) { s.gains.K_D = Vec2(2, 2000); },
                "condition (20) min_i k_Di > max_i m_di fails: min k_D = 2 <= max m_d = 2"},
        BadGain{"M0 not positive definite", [](auto& s) { s.theta_d0(1) = 2.0; },
                "theta_d^(0) gives an inertia matrix that is not positive definite"},
        BadGain{"theta_k^(0) <= 0", [](auto& s) { s.theta_k0(1) = 0; },
                "theta_k^(0) must be a positive definite"},
        BadGain{"K_P <= 0", [](auto& s) { s.K_P(0) = -1; },
                "K_P must be a positive definite diagonal matrix"}),
    [](const ::testing::TestParamInfo<BadGain>& info) {
      std::string n = info.param.what;
      for (auto& ch : n) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return n;
    });

TEST(AdaptiveImpedance, AcceptsThePaperGains) {
  for (const auto& s :
       {ictl::scenarios::impedance_t1_lissajous(), ictl::scenarios::impedance_t2_ring()}) {
    EXPECT_NO_THROW(Controller(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                               Controller::Options::unclipped()))
        << s.name;
    using TanhLaw = ictl::AdaptiveImpedanceController<Arm, ictl::TanhPotential<double, 2>>;
    EXPECT_NO_THROW((TanhLaw(Arm(), ictl::TanhPotential<double, 2>(s.K_P), s.gains, s.theta_d0,
                             s.theta_k0, TanhLaw::Options::unclipped())));
  }
}

TEST(AdaptiveImpedance, TanhPotentialMatchesRemark1) {
  const ictl::TanhPotential<double, 2> p(Vec2(3, 5));
  const Vec2 xi(0.7, -2.0);
  EXPECT_NEAR(p.value(xi), 3 * std::log(std::cosh(0.7)) + 5 * std::log(std::cosh(-2.0)), 1e-14);
  EXPECT_LT((p.gradient(xi) - Vec2(3 * std::tanh(0.7), 5 * std::tanh(-2.0))).norm(), 1e-15);
  // grad is the derivative of the value
  const double h = 1e-6;
  EXPECT_NEAR((p.value(xi + Vec2(h, 0)) - p.value(xi - Vec2(h, 0))) / (2 * h), p.gradient(xi)(0),
              1e-8);
  EXPECT_TRUE(std::isfinite(p.value(Vec2(1e300, -1e300))));
}

TEST(AdaptiveImpedance, SingularEstimatedJacobianGivesAFaultNotANan) {
  const Controller ctrl = paper_controller();
  Controller::MeasurementType m;
  m.q = Vec2(0.3, 0.0);  // sin q2 = 0: J^ singular
  m.x = Arm::position(Arm::workspace(m.q), Arm::table1_kinematics());
  const auto out = ctrl.evaluate(m, {}, ctrl.initial_state(m));
  EXPECT_EQ(out.status, ictl::ControlStatus::singular_jacobian);
  EXPECT_TRUE(out.u.allFinite());
  EXPECT_TRUE(out.state_dot.allFinite());
}

}  // namespace

namespace {

// Estimates that stopped being physical are reported; the command changes only on opt-in, and then
// by exactly delta_M of (25).
TEST(AdaptiveImpedance, ReportsAnIndefiniteInertiaEstimate) {
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  ictl::Measurement<double, 2, 2> m;
  m.q = Vec2(0.3, 1.1);
  m.qd = Vec2(0.4, -0.7);
  m.x = Arm::position(Arm::workspace(m.q), Arm::table1_kinematics());
  ictl::TaskReference<double, 2> ref;
  ref.x = m.x + Vec2(0.01, -0.02);
  for (const bool drop : {false, true}) {
    Controller::Options o = Controller::Options::unclipped();
    o.drop_indefinite_inertia = drop;
    const Controller law(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                         ictl::AccelerationSource::filtered, o);
    Controller::State st = law.initial_state(m);
    st.v_a() = Vec2(0.1, -0.3);  // alpha != 0, so delta_M qdd is not zero
    const auto good = law.evaluate(m, ref, st);
    EXPECT_TRUE(good.inertia_estimate_positive);

    // theta_d3 (theta_d1 - theta_d3) < theta_d2^2: det M < 0 at every q2.
    Controller::State bad = st;
    bad.theta_d_hat() << 0.1, 0.5, 0.2, 30.0, 1.0;
    ASSERT_LT(Arm::inertia(Arm::workspace(m.q), bad.theta_d_hat()).determinant(), 0);
    const auto out = law.evaluate(m, ref, bad);
    EXPECT_FALSE(out.inertia_estimate_positive);
    EXPECT_EQ(out.status, ictl::ControlStatus::ok);
    const Arm::JointMatrix delta_M = Arm::inertia(Arm::workspace(m.q), bad.theta_d_hat()) -
                                     Arm::inertia(Arm::workspace(m.q), s.theta_d0);
    // The law as written, recomputed from its own pieces: dropping delta_M differs by it exactly.
    const Controller::Options keep = Controller::Options::unclipped();
    const Controller as_written(Arm(), Pd(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                                ictl::AccelerationSource::filtered, keep);
    const Vec2 u_law = as_written.evaluate(m, ref, bad).u;
    if (drop) {
      EXPECT_LT((out.u - (u_law - delta_M * out.qdd_used)).norm(), 1e-9 * u_law.norm());
      EXPECT_GT((out.u - u_law).norm(), 1e-3);
    } else {
      EXPECT_EQ(out.u, u_law);
    }
  }
}

}  // namespace
