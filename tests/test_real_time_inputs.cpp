// The inputs of the real-time path beyond the sensor readings of tests/test_reliability.cpp: the
// tick's period dt, the torque-rate limiter around a law (its period, its first command, a
// poisoned law command), the stiffness bound at the smallest margin a design may have, a reading
// outside the range the bounds were certified on, gains whose products overflow, and what each
// law returns on a fault. Each is a fault reported by the status with the state held, or a
// rejection at construction, never a command beyond the limits.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/fixed_period.hpp"
#include "ictl/controllers/rate_limit.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "support/rejection.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Arm = ictl::TwoLinkArm<double>;
using Impedance = ictl::AdaptiveImpedanceController<Arm>;
using Sat = ictl::LinearTanhSaturation<double>;
using SatD = ictl::HardSaturation<double>;
using Stiffness = ictl::SaturatingStiffnessController<ictl::Rotradi<double>, Sat, SatD>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// [AI] Test 2's law, limits (150, 15) N m.
Impedance impedance() {
  const auto s = ictl::scenarios::impedance_t2_ring();
  Impedance::Options o;
  o.torque_limit = Vec2(150, 15);
  return Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                   ictl::AccelerationSource::filtered, o);
}

// [SS] Test 2 on ROTRADI, SP-SD.
Stiffness stiffness() {
  const auto s = ictl::scenarios::stiffness_t2_rotradi();
  Stiffness::Gains g;
  g.K_P = s.K_P;
  g.K_D = s.K_D;
  g.T = s.T;
  g.rule = s.rule;
  const std::array<Sat, 3> sp = {Sat(s.L_ratio * s.M_P(0), s.M_P(0)),
                                 Sat(s.L_ratio * s.M_P(1), s.M_P(1)),
                                 Sat(s.L_ratio * s.M_P(2), s.M_P(2))};
  const std::array<SatD, 3> sd = {SatD(s.M_D(0)), SatD(s.M_D(1)), SatD(s.M_D(2))};
  return Stiffness(ictl::Rotradi<double>(), g, sp, sd);
}

Impedance::MeasurementType arm_reading(double t) {
  Impedance::MeasurementType m;
  m.q = Vec2(0.3 + 0.2 * std::sin(t), 1.2 + 0.1 * std::cos(3 * t));
  m.qd = Vec2(0.2 * std::cos(t), -0.3 * std::sin(3 * t));
  m.x = Arm().position(Arm::workspace(m.q));
  return m;
}

Impedance::Reference arm_reference(double t) {
  Impedance::Reference r;
  r.x = Vec2(0.5 + 0.1 * std::cos(t), -0.4 + 0.1 * std::sin(t));
  r.xd = Vec2(-0.1 * std::sin(t), 0.1 * std::cos(t));
  r.xdd = Vec2(-0.1 * std::cos(t), -0.1 * std::sin(t));
  return r;
}

const std::vector<double>& bad_periods() {
  static const std::vector<double> dts = {
      kNaN,  kInf,  -kInf,
      0.0,   -1e-3, -0.0,
      1e300, 1.5,   std::numeric_limits<double>::denorm_min() * -1};
  return dts;
}

TEST(Period, ATickWithoutAValidPeriodHoldsTheStateAndSaysSo) {
  // Today's ictl::step advanced the state by any dt: NaN made it NaN (zero torque forever), -1 ms
  // ran the filters backwards, 1e300 carried the estimates to 1e299.
  const Impedance law = impedance();
  const auto m = arm_reading(0.1);
  const auto r = arm_reference(0.1);
  const Impedance::State s0 = law.initial_state(m);
  for (double dt : bad_periods()) {
    Impedance::State s = s0;
    const auto out = ictl::step(law, m, r, s, dt);
    EXPECT_EQ(out.status, ictl::ControlStatus::invalid_period) << dt;
    EXPECT_TRUE((s.array() == s0.array()).all()) << dt;  // bit for bit
    EXPECT_TRUE((out.u.array() == law.evaluate(m, r, s0).u.array()).all()) << dt;
  }
  Impedance::State s = s0;
  EXPECT_EQ(ictl::step(law, m, r, s, 1e-3).status, ictl::ControlStatus::ok);
  EXPECT_FALSE((s.array() == s0.array()).all());
  EXPECT_TRUE(ictl::valid_period(ictl::longest_period<double>()));

  // A stateless law reports it too; a measurement fault keeps its own status.
  const Stiffness st = stiffness();
  Stiffness::MeasurementType ms;
  ms.q = Vec3(0.1, 0.5, -0.8);
  ms.x = ictl::Rotradi<double>().position(ictl::Rotradi<double>().workspace(ms.q));
  Stiffness::Reference rs;
  rs.x = ms.x + Vec3(0.01, 0, 0);
  Stiffness::State none;
  EXPECT_EQ(ictl::step(st, ms, rs, none, kNaN).status, ictl::ControlStatus::invalid_period);
  ms.qd(1) = kNaN;
  EXPECT_EQ(ictl::step(st, ms, rs, none, kNaN).status, ictl::ControlStatus::invalid_measurement);
}

TEST(Period, ABadTickInARunLeavesTheRestOfTheRunAsItWas) {
  // 2000 ticks of 1 ms; the same run with a bad dt inserted at tick 700 (its measurement repeated)
  // gives the same commands afterwards, bit for bit.
  const Impedance law = impedance();
  for (double bad : bad_periods()) {
    Impedance::State a = law.initial_state(arm_reading(0)), b = a;
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      const double t = 1e-3 * k;
      if (k == 700) {
        ictl::step(law, arm_reading(t), arm_reference(t), b, bad);
      }
      const auto ua = ictl::step(law, arm_reading(t), arm_reference(t), a, 1e-3).u;
      const auto ub = ictl::step(law, arm_reading(t), arm_reference(t), b, 1e-3).u;
      worst = std::max(worst, (ua - ub).cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(worst, 0.0) << "dt = " << bad;
  }
}

// A law whose command is NaN on the ticks its schedule names: the limiter must not pass it on.
template <class Law>
class Poisoned : public Law {
 public:
  Poisoned(const Law& law, std::vector<bool> schedule) : Law(law), schedule_(std::move(schedule)) {}
  typename Law::Output evaluate(const typename Law::MeasurementType& m,
                                const typename Law::Reference& r,
                                const typename Law::State& s) const noexcept {
    auto out = Law::evaluate(m, r, s);
    const std::size_t k = calls_++;
    if (k < schedule_.size() && schedule_[k]) {
      out.u(k % Law::N) = kNaN;
    }
    return out;
  }

 private:
  std::vector<bool> schedule_;
  mutable std::size_t calls_ = 0;
};

TEST(RateLimit, RejectsAPeriodOrAFirstCommandItCannotKeep) {
  const Stiffness law = stiffness();
  const Vec3 r(500, 500, 100);
  const Vec3 T = law.torque_limits();
  using Limited = ictl::RateLimited<Stiffness>;
  EXPECT_REJECTED(Limited(law, r, 1e300), "period = 1e+300 must lie in (0, 1] s");
  EXPECT_REJECTED(Limited(law, r, kNaN), "period = nan must lie in (0, 1] s");
  EXPECT_REJECTED(Limited(law, r, -1e-3), "period = -0.001 must lie in (0, 1] s");
  EXPECT_REJECTED(Limited(law, Vec3(500, kInf, 100), 1e-3), "max_rate[2] = inf must be finite");
  EXPECT_REJECTED(Limited(law, r, 1e-3, Vec3(0, 2 * T(1), 0)),
                  "u_before[2] = 300 exceeds the law's torque limit 150");
  EXPECT_REJECTED(Limited(law, r, 1e-3, Vec3(kNaN, 0, 0)), "u_before[1] = nan must be finite");
  const Limited ok(law, r, 1e-3, T);  // at the limit: allowed
  Stiffness::MeasurementType m;
  EXPECT_REJECTED(ok.initial_state(m, Vec3(0, 0, -16)),
                  "u_before[3] = -16 exceeds the law's torque limit 15");
}

// Random 1 kHz-ish ticks of the limited [SS] law: dt in [0.25, 2] ms, 1% of the ticks with a dt
// that is not a period, 1% with a NaN law command, and the readings of a random walk. On every
// tick: |du_i| <= r_i dt (zero on a faulty tick), |u_i| <= T_i, everything finite; after the last
// fault the command reaches the law's again.
TEST(RateLimit, HoldsTheRateAndTheLimitsOverTenToTheFiveRandomTicks) {
  constexpr int kTicks = 100000, kQuiet = 3000;
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<bool> poison(kTicks);
  for (int k = 0; k < kTicks - kQuiet; ++k) {
    poison[k] = unit(gen) < 0.01;
  }
  const Stiffness base = stiffness();
  const Poisoned<Stiffness> law(base, poison);
  const Vec3 rate(500, 500, 100);
  const Vec3 T = base.torque_limits();
  const ictl::RateLimited<Poisoned<Stiffness>> limited(law, rate, 1e-3);
  const ictl::Rotradi<double> robot;
  Stiffness::MeasurementType m;
  m.q = Vec3(0.1, 0.6, -0.9);
  Stiffness::Reference ref;
  ref.x = robot.position(robot.workspace(m.q)) + Vec3(0.05, -0.03, 0.04);
  auto s = limited.initial_state(m);
  Vec3 prev = s.tail<3>();
  double worst_rate = 0, worst_limit = -kInf;
  int faults = 0, bad_status = 0, non_finite = 0, moved_on_fault = 0;
  for (int k = 0; k < kTicks; ++k) {
    const bool quiet = k >= kTicks - kQuiet;
    double dt = 1e-3 * (0.25 + 1.75 * unit(gen));
    if (!quiet && unit(gen) < 0.01) {
      dt = bad_periods()[k % bad_periods().size()];
    }
    if (!quiet) {  // a random walk of the arm, bounded
      for (int i = 0; i < 3; ++i) {
        m.q(i) = std::clamp(m.q(i) + 0.01 * (unit(gen) - 0.5), -2.5, 2.5);
        m.qd(i) = 4 * (unit(gen) - 0.5);
      }
      m.x = robot.position(robot.workspace(m.q));
    }
    const auto out = ictl::step(limited, m, ref, s, dt);
    const bool faulty = !ictl::valid_period(dt) || !out.u_law.allFinite();
    faults += faulty;
    non_finite += !out.u.allFinite();
    bad_status += faulty == (out.status == ictl::ControlStatus::ok);
    const Vec3 du = (out.u - prev).cwiseAbs();
    if (faulty) {
      moved_on_fault += du.maxCoeff() != 0;
    } else {
      worst_rate = std::max(worst_rate, (du.array() / (rate.array() * dt)).maxCoeff());
    }
    worst_limit = std::max(worst_limit, (out.u.cwiseAbs() - T).maxCoeff());
    EXPECT_TRUE((s.tail<3>().array() == out.u.array()).all()) << "the state keeps what was sent";
    prev = out.u;
  }
  const auto last = ictl::step(limited, m, ref, s, 1e-3);
  std::printf("10^5 ticks: %d faulty, largest |du|/(r dt) %.17g, largest |u| - T %.3g\n", faults,
              worst_rate, worst_limit);
  EXPECT_GT(faults, 1500);
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(bad_status, 0);
  EXPECT_EQ(moved_on_fault, 0);
  EXPECT_LE(worst_rate, 1 + 1e-12);
  EXPECT_LE(worst_limit, 0.0);
  EXPECT_LT((last.u - last.u_law).cwiseAbs().maxCoeff(), 1e-12);  // recovered
}

TEST(RateLimit, ATickShorterThanThePeriodMovesTheCommandLess) {
  // A 0.5 ms loop around a limiter built for 1 ms: the rate is still r (the 1 ms step per 0.5 ms
  // tick gave 2 r; a tick of half the period with the old bookkeeping gave 3 r).
  const Stiffness law = stiffness();
  const Vec3 rate(500, 500, 100);
  const ictl::RateLimited<Stiffness> limited(law, rate, 1e-3);
  const ictl::Rotradi<double> robot;
  Stiffness::MeasurementType m;
  m.q = Vec3(0.1, 0.6, -0.9);
  m.x = robot.position(robot.workspace(m.q));
  Stiffness::Reference ref;
  ref.x = m.x + Vec3(0.2, 0, 0);  // a large step: the limit is active for many ticks
  auto s = limited.initial_state(m);
  double worst = 0;
  for (double dt : {5e-4, 5e-4, 1e-3, 2.5e-4, 5e-4, 2e-3, 5e-4}) {
    const Vec3 before = s.tail<3>();
    const auto out = ictl::step(limited, m, ref, s, dt);
    worst = std::max(worst, ((out.u - before).cwiseAbs().array() / (rate.array() * dt)).maxCoeff());
  }
  EXPECT_LE(worst, 1 + 1e-12);
  EXPECT_GT(worst, 1 - 1e-12);  // and the limit was active
}

// --- The stiffness bound at the smallest margin ---------------------------------------------

// The state that drives |u_i| to its bound at configuration q: every saturation at its bound with
// the sign of J_ji (xbar and xd far out along -sign J_ji), so u_i = +-sum_j |J_ji| (M_Pj + M_Dj)
// + g_i; the larger magnitude of the two signs, unclipped (J^T u_x + g, the law's own sum), over
// T_i.
template <class Law, class Robot>
double worst_ratio(const Law& law, const Robot& robot, const Vec3& q, int i) {
  const auto ws = robot.workspace(q);
  const auto J = robot.jacobian(ws);
  double worst = 0;
  for (double sign : {1.0, -1.0}) {
    typename Law::MeasurementType m;
    m.q = q;
    m.x = robot.position(ws);
    typename Law::Reference ref;
    Vec3 xd;
    for (int j = 0; j < 3; ++j) {
      const double d = J(j, i) >= 0 ? -sign : sign;
      ref.x(j) = m.x(j) - d * 0.5;  // xbar_j = d * 0.5 m: saturated
      xd(j) = d * 0.5;              // saturated through K_D
    }
    m.qd = J.partialPivLu().solve(xd);
    if (!(m.qd.cwiseAbs().maxCoeff() < 1e3)) {
      return 0;  // near a singular J: a reading beyond bounds.qd, a fault, not a state of (16)
    }
    const auto out = law.evaluate(m, ref, {});
    EXPECT_EQ(out.status, ictl::ControlStatus::ok);
    const Vec3 unclipped = J.transpose() * out.u_x + robot.gravity(ws);
    worst = std::max(worst, std::abs(unclipped(i)) / law.torque_limits()(i));
  }
  return worst;
}

TEST(Bound, TheSmallestMarginADesignMayHaveKeepsTheUnclippedCommandBelowT) {
  // Today a margin of 1e-17 (1 - epsilon == 1) was accepted and the unclipped command of ROTRADI's
  // SPD reached 15.000000000000002 against T_3 = 15: only the clip kept the output at T_3. Now the
  // check reads (19) with (1 - kappa) T_i and the envelope's margin is at least kappa.
  const ictl::Rotradi<double> r;
  const Vec3 T(50, 150, 15);
  const double kappa = ictl::design_slack<double>();
  EXPECT_REJECTED((ictl::stiffness_envelope<double, 3, 3>(T, r.gravity_bound(), r.jacobian_bound(),
                                                          ictl::StiffnessForm::spd, Vec3(1, 1, 2),
                                                          Vec3::Zero(), 1e-17)),
                  "epsilon = 1e-17 must lie in [1e-09, 1)");
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (auto form : {ictl::StiffnessForm::sp_sd, ictl::StiffnessForm::spd}) {
    const auto e = ictl::stiffness_envelope<double, 3, 3>(
        T, r.gravity_bound(), r.jacobian_bound(), form, Vec3(1, 1, 2), Vec3::Constant(0.1), kappa);
    EXPECT_TRUE(e.design.sufficient());
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(e.margin(i), kappa * T(i)) << "joint " << i + 1;  // the stated slack
    }
    Stiffness::Gains g;
    g.form = form;
    g.K_P = Vec3(1e4, 1e4, 1e4);
    g.K_D = Vec3(1e3, 1e3, 1e3);
    g.T = T;
    const std::array<Sat, 3> sp = {Sat(0.9 * e.M_P(0), e.M_P(0)), Sat(0.9 * e.M_P(1), e.M_P(1)),
                                   Sat(0.9 * e.M_P(2), e.M_P(2))};
    const std::array<SatD, 3> sd = {SatD(std::max(e.M_D(0), 1e-3)), SatD(std::max(e.M_D(1), 1e-3)),
                                    SatD(std::max(e.M_D(2), 1e-3))};
    // SPD has no M_D in its bound; SP-SD's are the envelope's.
    const Stiffness law(r, g, sp,
                        form == ictl::StiffnessForm::sp_sd
                            ? std::array<SatD, 3>{SatD(e.M_D(0)), SatD(e.M_D(1)), SatD(e.M_D(2))}
                            : sd);
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 q(angle(gen), angle(gen), angle(gen));
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, worst_ratio(law, r, q, i));
      }
    }
    // Measured 0.9775 for both forms: on ROTRADI the Cauchy-Schwarz step of (16) is not tight
    // where gravity peaks, so the exact worst case lies below T; the stub below reaches it.
    std::printf("ROTRADI %s at margin kappa: largest unclipped |u_i| / T_i = %.17g\n",
                form == ictl::StiffnessForm::sp_sd ? "SP-SD" : "SPD", worst);
    EXPECT_LT(worst, 1.0);
  }
}

// A model on which (16) is attained: every column of J is w / |w| (B_Ji = 1) and g is constant at
// B_g, so with the saturations at their bounds u_i = |M_P + M_D| + B_gi = demand + B_gi exactly.
struct TightModel {
  using Scalar = double;
  static constexpr int kDof = 3;
  static constexpr int kTaskDim = 3;
  using JointVector = Vec3;
  using Jacobian = Eigen::Matrix3d;
  struct Workspace {};
  static Vec3 w() { return Vec3(1, 1, 2); }
  Workspace workspace(const Vec3&) const { return {}; }
  Vec3 position(const Workspace&) const { return Vec3::Zero(); }
  Jacobian jacobian(const Workspace&) const { return w().normalized() * Vec3::Ones().transpose(); }
  Vec3 gravity(const Workspace&) const { return gravity_bound(); }
  Vec3 gravity_bound() const { return Vec3(20, 100, 9); }
  Vec3 jacobian_bound() const { return Vec3::Ones(); }
};

TEST(Bound, WhereTheBoundIsAttainedTheCommandStaysKappaBelowT) {
  using Law = ictl::SaturatingStiffnessController<TightModel, Sat, SatD>;
  const TightModel model;
  const Vec3 T(50, 150, 15);
  const double kappa = ictl::design_slack<double>();
  for (auto form : {ictl::StiffnessForm::sp_sd, ictl::StiffnessForm::spd}) {
    const auto e = ictl::stiffness_envelope<double, 3, 3>(
        T, model.gravity_bound(), model.jacobian_bound(), form, TightModel::w(),
        form == ictl::StiffnessForm::sp_sd ? Vec3::Constant(0.1) : Vec3::Zero(), kappa);
    Law::Gains g;
    g.form = form;
    g.K_P = Vec3(1e4, 1e4, 1e4);
    g.K_D = Vec3(1e3, 1e3, 1e3);
    g.T = T;
    const Vec3 MD = form == ictl::StiffnessForm::sp_sd ? e.M_D : Vec3::Constant(1e-3);
    const Law law(model, g,
                  {Sat(0.9 * e.M_P(0), e.M_P(0)), Sat(0.9 * e.M_P(1), e.M_P(1)),
                   Sat(0.9 * e.M_P(2), e.M_P(2))},
                  {SatD(MD(0)), SatD(MD(1)), SatD(MD(2))});
    Law::MeasurementType m;
    m.qd = Vec3::Constant(-1.0);  // xd_j = -4/sqrt(6) w_j-ward: s_D at -M_D
    Law::Reference ref;
    ref.x = Vec3::Constant(1.0);  // xbar = -1 m: s_P at -M_P, far into the tanh's flat part
    const auto out = law.evaluate(m, ref, {});
    ASSERT_EQ(out.status, ictl::ControlStatus::ok);
    const Vec3 unclipped = model.jacobian({}).transpose() * out.u_x + model.gravity({});
    const Vec3 left = T - unclipped;
    std::printf(
        "%s, margin kappa, the bound attained: T - u = (%.3g, %.3g, %.3g), kappa T_3 = %.3g\n",
        form == ictl::StiffnessForm::sp_sd ? "SP-SD" : "SPD", left(0), left(1), left(2),
        kappa * T(2));
    // The joint the design binds (smallest (T_i - B_gi)/B_Ji: joint 3) keeps kappa T_3, to within
    // the rounding of the sums (a few ulps of T_3, far below kappa T_3 = 1.5e-8).
    EXPECT_GE(left(2), 0.9 * kappa * T(2));
    EXPECT_GT(left.minCoeff(), 0.0);
  }
}

// --- A reading outside the range the bounds were certified on --------------------------------

TEST(Bound, APrismaticReadingBeyondItsStrokeIsAFault) {
  // The SCARA as a chain with its quill turned radial (along the forearm, stroke [0, 0.3] m): the
  // stroke moves the tool and the quill's mass away from both vertical axes, so it enters B_g and
  // B_J, certified for |q_3| <= 0.3. Today 900 m on the stroke was a normal reading (the unclipped
  // command 96 T_1, status ok, only the clip holding the output at T_1); now it is a fault with the
  // gravity torque, like any absurd reading. The SCARA's own vertical quill enters no bound, so
  // it has no range.
  using Chain = ictl::ChainModel<double, 3>;
  using Law = ictl::SaturatingStiffnessController<Chain, Sat, SatD>;
  EXPECT_TRUE(std::isinf(Chain(ictl::chains::scara()).bounds_range()(2)));
  ictl::ChainDescription d = ictl::chains::scara();
  d.joints[2].axis = Vec3::UnitX();
  d.joints[2].upper = 0.3;
  const Chain c(d);
  EXPECT_EQ(c.bounds_range()(2), 0.3);
  EXPECT_TRUE(std::isinf(c.bounds_range()(0)));
  const Vec3 T(150, 15, 130);
  const auto e = ictl::stiffness_envelope<double, 3, 3>(T, c.gravity_bound(), c.jacobian_bound(),
                                                        ictl::StiffnessForm::sp_sd, Vec3(1, 1, 1),
                                                        Vec3::Constant(0.1), 0.05);
  Law::Gains g;
  g.K_P = Vec3(1e4, 1e4, 1e4);
  g.K_D = Vec3(1e3, 1e3, 1e3);
  g.T = T;
  const Law law(
      c, g,
      {Sat(0.9 * e.M_P(0), e.M_P(0)), Sat(0.9 * e.M_P(1), e.M_P(1)), Sat(0.9 * e.M_P(2), e.M_P(2))},
      {SatD(e.M_D(0)), SatD(e.M_D(1)), SatD(e.M_D(2))});
  for (double stroke : {0.1, 0.3, -0.3, 0.3000001, 900.0, -0.7}) {
    Law::MeasurementType m;
    m.q = Vec3(0.2, -0.4, stroke);
    m.x = c.position(c.workspace(m.q));
    Law::Reference ref;
    ref.x = m.x + Vec3(0.1, 0, 0);
    const auto out = law.evaluate(m, ref, {});
    const bool inside = std::abs(stroke) <= 0.3;
    EXPECT_EQ(out.status,
              inside ? ictl::ControlStatus::ok : ictl::ControlStatus::invalid_measurement)
        << stroke;
    if (!inside) {
      const Vec3 gravity = c.gravity(c.workspace(m.q)).cwiseMax(-T).cwiseMin(T);
      EXPECT_TRUE((out.u.array() == gravity.array()).all()) << stroke;
    }
  }
}

// --- What each law returns on a fault, and gains whose products overflow ----------------------

// ROTRADI whose Jacobian is NaN where sin q_1 > 0.8: a law that produces a non-finite value.
struct BrokenRotradi : ictl::Rotradi<double> {
  Jacobian jacobian(const Workspace& t) const {
    Jacobian J = ictl::Rotradi<double>::jacobian(t);
    if (t.s1 > 0.8) {  // q_1 near 1.2
      J(0, 0) = kNaN;
    }
    return J;
  }
};

TEST(Policy, TheStiffnessLawAnswersANonFiniteResultWithGravity) {
  // As docs/reliability.md has it: gravity compensation within T (today: zero torque).
  using Law = ictl::SaturatingStiffnessController<BrokenRotradi, Sat, SatD>;
  const Stiffness good = stiffness();
  Law::Gains g;
  g.K_P = good.gains().K_P;
  g.K_D = good.gains().K_D;
  g.T = good.gains().T;
  g.rule = good.gains().rule;
  const auto s = ictl::scenarios::stiffness_t2_rotradi();
  const Law law(
      BrokenRotradi(), g,
      {Sat(0.9 * s.M_P(0), s.M_P(0)), Sat(0.9 * s.M_P(1), s.M_P(1)), Sat(0.9 * s.M_P(2), s.M_P(2))},
      {SatD(s.M_D(0)), SatD(s.M_D(1)), SatD(s.M_D(2))});
  Law::MeasurementType m;
  m.q = Vec3(1.2, 0.5, -0.8);
  m.x = BrokenRotradi().position(BrokenRotradi().workspace(m.q));
  Law::Reference ref;
  ref.x = m.x;
  const auto out = law.evaluate(m, ref, {});
  EXPECT_EQ(out.status, ictl::ControlStatus::non_finite);
  const Vec3 gravity = BrokenRotradi().gravity(BrokenRotradi().workspace(m.q));
  EXPECT_TRUE((out.u.array() == gravity.cwiseMax(-g.T).cwiseMin(g.T).array()).all())
      << out.u.transpose();
  EXPECT_GT(out.u.norm(), 1.0);
}

TEST(Policy, TheStiffnessLawReadsNeitherTheReferenceVelocityNorTheContactForce) {
  // Fields a law does not read are not checked (docs/reliability.md): the command is the same and
  // ok with NaN in x_d-dot, x_d-ddot and f_e.
  const Stiffness law = stiffness();
  Stiffness::MeasurementType m;
  m.q = Vec3(0.1, 0.5, -0.8);
  m.qd = Vec3(0.2, -0.1, 0.3);
  m.x = ictl::Rotradi<double>().position(ictl::Rotradi<double>().workspace(m.q));
  Stiffness::Reference ref;
  ref.x = m.x + Vec3(0.02, -0.01, 0.03);
  const auto a = law.evaluate(m, ref, {});
  m.fe = Vec3(kNaN, kInf, 1e300);
  ref.xd = Vec3(kNaN, 0, 0);
  ref.xdd = Vec3(0, -kInf, 0);
  const auto b = law.evaluate(m, ref, {});
  EXPECT_EQ(b.status, ictl::ControlStatus::ok);
  EXPECT_TRUE((a.u.array() == b.u.array()).all());
}

TEST(Policy, GainsWhoseProductsWithAValidReadingOverflowAreRejected) {
  // K_P = K_D = 1e306: K_P xbar overflowed to Inf at valid readings and a NaN task force became
  // zero with status ok.
  const auto s = ictl::scenarios::stiffness_t2_rotradi();
  Stiffness::Gains g = stiffness().gains();
  g.K_P = Vec3(1e306, 1, 1);
  g.K_D = Vec3(1e306, 1, 1);
  const std::array<Sat, 3> sp = {Sat(0.9 * s.M_P(0), s.M_P(0)), Sat(0.9 * s.M_P(1), s.M_P(1)),
                                 Sat(0.9 * s.M_P(2), s.M_P(2))};
  const std::array<SatD, 3> sd = {SatD(s.M_D(0)), SatD(s.M_D(1)), SatD(s.M_D(2))};
  EXPECT_REJECTED(Stiffness(ictl::Rotradi<double>(), g, sp, sd),
                  "K_P[1] = 1e+306 and K_D[1] = 1e+306 overflow at the largest valid reading");
  g.K_P = Vec3(1e4, 1e4, 1e4);
  g.K_D = Vec3(1e3, 1e3, 1e3);
  g.bounds.x = 1e306;
  EXPECT_REJECTED(Stiffness(ictl::Rotradi<double>(), g, sp, sd), "lower them or bounds.x");
}

TEST(Policy, TheAdaptiveLawNeedsItsTorqueLimitSaid) {
  // Left at its default, the law commanded 6.7e13 N m at valid extreme readings; now an unset
  // limit is rejected, and infinity is a choice.
  const auto s = ictl::scenarios::impedance_t2_ring();
  EXPECT_REJECTED(
      Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0),
      "torque_limit[1] was not set: give Options::torque_limit the actuator limits");
  Impedance::Options o;
  o.torque_limit = Vec2(kInf, kInf);
  EXPECT_NO_THROW(Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0,
                            s.theta_k0, ictl::AccelerationSource::filtered, o));
}

}  // namespace
