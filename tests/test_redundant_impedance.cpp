// The adaptive impedance law on a redundant arm (the Franka Panda, n = 7 > m = 3): with the
// dynamically consistent inverse and the null-space posture term, the task-space closed loop is
// still (28a) of the proof (J J^# = I, J M0^-1 N^T = 0), so under the proof's assumptions (true
// qdd fed back, no friction, exact kinematics) V of (31) must not increase, posture term on or off;
// a sign flipped in (17) is caught. The posture term itself has no task effect.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "ictl/ictl.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/urdf/load.hpp"
#include "support/puma.hpp"
#include "support/rejection.hpp"
#include "support/run_length.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Panda = ictl::ChainModel<double, 7, 3, 1>;  // the tool length along the flange's z
using Vec7 = Panda::JointVector;
using Law = ictl::AdaptiveImpedanceController<Panda>;

const Panda& panda() {
  static const Panda p(ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda.urdf",
                                              "panda_link0", "panda_link8"),
                       Eigen::Matrix3d::Identity(),
                       {ictl::UncertainTranslation{"tool", Vec3::UnitZ()}});
  return p;
}

Vec7 ready() {
  Vec7 q;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

// A circle of 5 cm in a vertical plane in front of the ready pose, 2 rad/s.
struct Circle {
  Vec3 centre;
  ictl::TaskReference<double, 3> at(double t) const {
    const double c = std::cos(2 * t), s = std::sin(2 * t), r = 0.05;
    ictl::TaskReference<double, 3> ref;
    ref.x = centre + r * Vec3(c, 0, s);
    ref.xd = 2 * r * Vec3(-s, 0, c);
    ref.xdd = -4 * r * Vec3(c, 0, s);
    return ref;
  }
};

template <bool FlipThetaD>
struct Mutant : Law {
  using Law::Law;
  Output evaluate(const MeasurementType& m, const Reference& r, const State& s) const noexcept {
    Output o = Law::evaluate(m, r, s);
    if (FlipThetaD) {
      o.state_dot.theta_d_hat() *= -1.0;
    }
    return o;
  }
};

Law::Gains gains() {
  Law::Gains g;
  g.M_d.setConstant(2);
  g.B_d.setConstant(50);
  g.K_d.setConstant(150);
  g.K_D.setConstant(400);
  g.Gamma_d.setConstant(0.05);
  g.Gamma_k.setConstant(1.0);
  g.Lambda_k.setConstant(50);
  g.lambda = 10;
  g.lambda_a = 1.0 / 60;
  return g;
}

struct Trace {
  double V0 = 0, max_increase = 0, task_error_end = 0, posture_start = 0, posture_end = 0;
};

// The proof's loop: the plant's true qdd fed back; the estimates start with 10 % error on every
// inertial parameter, the arm on the circle with its velocity plus a self-motion.
template <bool Flip>
Trace run(bool posture, double duration) {
  using Ctrl = Mutant<Flip>;
  using Loop = ictl::ClosedLoop<Panda, Ctrl, ictl::FreeSpace<double, 3>, Circle>;
  Law::Options o = Law::Options::unclipped();
  if (posture) {
    o.posture = ready();
    o.posture_stiffness.setConstant(20);
    o.posture_damping.setConstant(5);
  }
  const Ctrl law(panda(), ictl::PdPotential<double, 3>(Vec3::Constant(3000)), gains(),
                 Panda::DynParams(0.9 * panda().dynamic_parameters()),
                 panda().kinematic_parameters(), ictl::AccelerationSource::measured, o);
  const Vec3 x_ready = panda().position(panda().workspace(ready()));
  const Circle circle{x_ready - Vec3(0.05, 0, 0)};
  typename Loop::Options lo;
  lo.measured_acceleration = true;
  const Loop loop(panda(), law, {}, circle, lo);
  const auto q0 = ictl::inverse_kinematics(panda(), circle.at(0).x, ready());
  EXPECT_TRUE(q0.has_value());
  const auto w0 = panda().workspace(*q0);
  const Eigen::Matrix<double, 3, 7> J = panda().jacobian(w0);
  const Eigen::Matrix<double, 7, 3> Jp = J.transpose() * (J * J.transpose()).inverse();
  Vec7 self;
  self << 0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5;
  const Vec7 qd0 = Jp * circle.at(0).xd +
                   (Eigen::Matrix<double, 7, 7>::Identity() - Jp * J) * self;  // + self-motion
  ictl::SimulationSettings set;
  set.step = 1e-4;
  set.duration = duration;
  set.log_period = 1e-4;
  Trace tr;
  double prev = NAN;
  ictl::simulate(
      loop, loop.initial_state(*q0, qd0), set, [&](double t, const typename Loop::State& X) {
        const auto s = loop.signals(t, X);
        const double V = law.lyapunov(s.output, s.controller_state, panda().dynamic_parameters(),
                                      panda().kinematic_parameters());
        if (std::isnan(prev)) {
          tr.V0 = V;
          tr.posture_start = (s.measurement.q - ready()).norm();
        } else {
          tr.max_increase = std::max(tr.max_increase, V - prev);
        }
        prev = V;
        tr.task_error_end = (s.reference.x - s.measurement.x).norm();
        tr.posture_end = (s.measurement.q - ready()).norm();
      });
  return tr;
}

// RK4 at 1e-4 s, V at every step: measured largest step increase 0 with the posture term off and
// on; the flipped (17) raises V by 1.5e-6 (2.7e-7 of V(0)) in one step, 50 times the tolerance.
constexpr double kIncreaseTolerance = 1e-9;

void expect_v_does_not_increase(bool posture) {
  const Trace tr = run<false>(posture, 0.3);
  std::printf(
      "posture %s: V(0) = %.5g, largest step increase %.3g, final task error %.3g mm, "
      "|q - q_ready| %.3g -> %.3g rad\n",
      posture ? "on " : "off", tr.V0, tr.max_increase, 1e3 * tr.task_error_end, tr.posture_start,
      tr.posture_end);
  EXPECT_LE(tr.max_increase, kIncreaseTolerance * tr.V0);
  EXPECT_LT(tr.task_error_end, 2e-3);  // measured 0.6-0.7 mm after 0.3 s
}

// Two tests, so that ctest runs them side by side.
TEST(RedundantImpedance, VDoesNotIncreaseWithoutThePostureTerm) {
  expect_v_does_not_increase(false);
}

TEST(RedundantImpedance, VDoesNotIncreaseWithThePostureTerm) { expect_v_does_not_increase(true); }

TEST(RedundantImpedance, FlippedSignInAdaptationLaw17IsCaught) {
  // The rise comes within the first 0.02 s (1.44e-6 there, 1.5e-6 over 0.3 s): a short run is
  // enough to catch it, and keeps the sanitizer stage short.
  const Trace tr = run<true>(true, 0.03);
  std::printf("flipped (17): largest step increase of V = %.3g (V(0) = %.5g)\n", tr.max_increase,
              tr.V0);
  EXPECT_GT(tr.max_increase, kIncreaseTolerance * tr.V0);
}

TEST(RedundantImpedance, ThePostureTermHasNoTaskEffect) {
  // The same evaluation with the posture term on and off: the commands differ by N^T tau_n, and
  // J M0^-1 of that difference is zero (the task acceleration under M0^ is the same).
  Law::Options o = Law::Options::unclipped();
  o.posture = ready();
  o.posture_stiffness.setConstant(30);
  o.posture_damping.setConstant(4);
  const Panda::DynParams thd0 = 0.9 * panda().dynamic_parameters();
  const Law with(panda(), ictl::PdPotential<double, 3>(Vec3::Constant(3000)), gains(), thd0,
                 panda().kinematic_parameters(), ictl::AccelerationSource::filtered, o);
  const Law without(panda(), ictl::PdPotential<double, 3>(Vec3::Constant(3000)), gains(), thd0,
                    panda().kinematic_parameters(), Law::Options::unclipped());
  Law::MeasurementType m;
  m.q = ready() + 0.2 * Vec7::Ones();
  m.qd = 0.3 * Vec7::Ones();
  const auto w = panda().workspace(m.q);
  m.x = panda().position(w);
  Law::Reference r;
  r.x = m.x + Vec3(0.01, 0.02, -0.01);
  const Law::State s = without.initial_state(m);
  const Vec7 du = with.evaluate(m, r, s).u - without.evaluate(m, r, s).u;
  const Eigen::Matrix<double, 7, 7> M0 = panda().inertia(w, thd0);
  const Vec3 task = panda().jacobian(w) * M0.ldlt().solve(du);
  std::printf("posture torque %.3g N m, its task acceleration %.3g m/s^2\n", du.norm(),
              task.norm());
  EXPECT_GT(du.norm(), 1.0);
  EXPECT_LT(task.norm(), 1e-9 * (1 + du.norm()));
}

// The sampled-loop check of the adaptive law: its task damping acts through M_d^-1 on the task
// inertia the law assumes (M0^ = 0.9 M here), so T lambda = T 0.9 K_D / M_d exactly; the posture
// damping on the lightest joint is named, and beyond its stable limit the law is rejected.
TEST(RedundantImpedance, TheSampledLoopCheckNamesTheGainAndRejectsAnUnstableOne) {
  Law::Options o = Law::Options::unclipped();
  o.posture = ready();
  o.posture_stiffness.setConstant(20);
  o.posture_damping.setConstant(3);
  o.loop_period = 1e-3;
  const Panda::DynParams thd0 = 0.9 * panda().dynamic_parameters();
  auto build = [&](const Law::Options& opt) {
    return Law(panda(), ictl::PdPotential<double, 3>(Vec3::Constant(3000)), gains(), thd0,
               panda().kinematic_parameters(), opt);
  };
  const auto r = build(o).sampled_loop();
  std::printf("%s\n", r.report().c_str());
  ASSERT_EQ(r.findings.size(), 3U);
  EXPECT_EQ(r.findings[0].gain, "K_D");
  EXPECT_NEAR(r.findings[0].rate, 1e-3 * 0.9 * 400 / 2, 1e-6);
  const auto& f = r.findings[1];
  EXPECT_EQ(f.gain, "posture_damping");
  EXPECT_EQ(f.joint, 6);
  EXPECT_TRUE(r.stable());
  Law::Options beyond = o;
  beyond.posture_damping.setConstant(1.1 * f.value * f.stable_scale());
  try {
    build(beyond);
    ADD_FAILURE() << "an unstable posture damping was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("posture_damping: T lambda = 2.2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint 7 (panda_joint7)"), std::string::npos) << msg;
  }
  Law::Options bad = o;
  bad.loop_period = -1e-3;
  EXPECT_THROW(build(bad), std::invalid_argument);
  bad.loop_period = NAN;
  EXPECT_THROW(build(bad), std::invalid_argument);
  bad.loop_period = INFINITY;
  EXPECT_THROW(build(bad), std::invalid_argument);
  bad.loop_period = 2.0;  // beyond longest_period(): not a loop period
  EXPECT_THROW(build(bad), std::invalid_argument);
}

// --- The law on the pose (PoseTask): the Panda (n = 7 > m = 6) and the PUMA 560 (n = m = 6) ----

using Puma = ictl::ChainModel<double, 6, 3, 1>;  // the tool length along tool0's z

// Without its joints' viscous friction: the proof's plant has none (the law does not model it).
const Puma& puma() {
  static const Puma p(ictl_support::puma_without_viscous_friction(), Eigen::Matrix3d::Identity(),
                      {ictl::UncertainTranslation{"tool", Vec3::UnitZ()}});
  return p;
}

template <class Arm>
using PoseLaw = ictl::AdaptivePoseImpedanceController<Arm>;
template <class Arm>
using PoseTarget = ictl::HeldOrientation<double, ictl::SetPoint<double, 3>>;

// Gains for errors of 0.3 m and 120 degrees: both parts critically damped in free motion
// (s^2 + 20 s + 100 for the position, s^2 + 10 s + 25 for the rotation), K_D > M_d on each row.
// Gamma_d in proportion to each parameter's square (a zero one barely adapts): a turn of the wrist
// drives the estimates of its small inertias hard through J_w M0^-1, and a uniform gain (0.05, or
// a floor of 1e-6) makes M^ indefinite within 0.04-0.2 s; the loop of the proof, qdd fed back, is
// then ill-posed (M - M^ + M0 nearly singular).
template <class Arm>
typename PoseLaw<Arm>::Gains pose_gains(const Arm& arm) {
  typename PoseLaw<Arm>::Gains g;
  g.M_d.setConstant(2);
  g.B_d.setConstant(50);
  g.K_d.setConstant(150);
  g.K_D.setConstant(40);
  g.Gamma_d = (arm.dynamic_parameters().array().square() + 1e-12).matrix();
  g.Gamma_k.setConstant(1.0);
  g.Lambda_k.setConstant(50);
  g.lambda = 10;
  g.lambda_a = 1.0 / 60;
  g.rotation.M_d = 0.2;
  g.rotation.B_d = 3;
  g.rotation.K_d = 10;
  g.rotation.K_P = 5;
  g.rotation.K_D = 2;
  return g;
}

// A mutant that reverses the rotational damping: it reads w_d = 2 w, so that zeta_R = +w.
template <class Arm>
struct ReversedRotationalDamping : PoseLaw<Arm> {
  using Base = PoseLaw<Arm>;
  using Base::Base;
  typename Base::Output evaluate(const typename Base::MeasurementType& m,
                                 const typename Base::Reference& r,
                                 const typename Base::State& s) const noexcept {
    typename Base::Reference bent = r;
    const auto ws = this->model().workspace(m.q);
    bent.w_d = 2 * this->model().angular_jacobian(ws) * m.qd;
    return Base::evaluate(m, bent, s);
  }
};

struct PoseTrace {
  double V0 = 0, max_increase = 0, position_end = 0, angle_end = 0, angle_max = 0;
  double position_start = 0, angle_start = 0;
};

// The proof's loop (the plant's qdd fed back) from 0.29 m and 120 degrees off a set point, 10 % off
// every inertial parameter and 2 cm off the tool length; V (the honest law's, at each step) from
// the law or from a mutant driving the arm.
template <class Arm, class Driver>
PoseTrace pose_run(const Arm& arm, const typename Arm::JointVector& q0, double duration) {
  using Law = PoseLaw<Arm>;
  using Loop = ictl::ClosedLoop<Arm, Driver, ictl::FreeSpace<double, 3>, PoseTarget<Arm>>;
  typename Law::Options o = Law::Options::unclipped();
  if constexpr (Arm::kDof > 6) {
    o.posture = q0;
    o.posture_stiffness.setConstant(5);
    o.posture_damping.setConstant(2);
  }
  const typename Arm::DynParams thd0 = 0.9 * arm.dynamic_parameters();
  const typename Arm::KinParams thk0 = arm.kinematic_parameters().array() - 0.02;
  const ictl::PdPotential<double, 3> U(Vec3::Constant(200));
  const Law law(arm, U, pose_gains(arm), thd0, thk0, ictl::AccelerationSource::measured, o);
  const Driver driver(arm, U, pose_gains(arm), thd0, thk0, ictl::AccelerationSource::measured, o);
  const auto w0 = arm.workspace(q0);
  const Eigen::Quaterniond q_d(
      Eigen::AngleAxisd(2 * M_PI / 3, Vec3(1, 1, 0).normalized()).toRotationMatrix() *
      arm.orientation(w0));
  const PoseTarget<Arm> target(ictl::SetPoint<double, 3>(arm.position(w0) + Vec3(0.2, -0.15, 0.15)),
                               q_d);
  typename Loop::Options lo;
  lo.measured_acceleration = true;
  const Loop loop(arm, driver, {}, target, lo);
  ictl::SimulationSettings set;
  set.step = 2e-4;
  set.duration = duration;
  set.log_period = 2e-4;
  PoseTrace tr;
  tr.angle_start = 2 * M_PI / 3;
  tr.position_start = 0.25 * std::sqrt(1.36);  // |(0.2, -0.15, 0.15)|
  double prev = NAN;
  ictl::simulate(
      loop, loop.initial_state(q0, Arm::JointVector::Zero()), set,
      [&](double t, const typename Loop::State& X) {
        const auto sig = loop.signals(t, X);
        const auto out = law.evaluate(sig.measurement, sig.reference, sig.controller_state);
        const double V = law.lyapunov(out, sig.controller_state, arm.dynamic_parameters(),
                                      arm.kinematic_parameters());
        if (std::isnan(prev)) {
          tr.V0 = V;
        } else {
          tr.max_increase = std::max(tr.max_increase, V - prev);
        }
        prev = V;
        tr.position_end = (sig.reference.x - sig.measurement.x).norm();
        tr.angle_end = out.e_R.norm();
        tr.angle_max = std::max(tr.angle_max, tr.angle_end);
      });
  return tr;
}

Vec7 panda_start() {
  Vec7 q;
  q << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  return q;
}
Puma::JointVector puma_start() {
  Puma::JointVector q;
  q << 0.2, -0.5, 0.4, 0.3, 0.9, 0.2;
  return q;
}

template <class Arm>
void expect_the_pose_law_keeps_v(const char* name, const Arm& arm,
                                 const typename Arm::JointVector& q0) {
  const PoseTrace tr = pose_run<Arm, PoseLaw<Arm>>(arm, q0, ictl_support::run_length(2.0));
  std::printf(
      "%s, pose law from 0.29 m and 120 degrees: V(0) = %.5g, largest step increase %.3g; at %.3g "
      "s |x_d - x| = %.3g mm, |e| = %.3g rad (largest %.3g)\n",
      name, tr.V0, tr.max_increase, ictl_support::run_length(2.0), 1e3 * tr.position_end,
      tr.angle_end, tr.angle_max);
  EXPECT_LE(tr.max_increase, kIncreaseTolerance * tr.V0);
  // The estimates start 10 % off and converge slowly (the proof is asymptotic): at 2 s the errors
  // are 4-10 % (position) and 9-13 % (orientation) of the initial ones. Asked: below a quarter
  // (the whole run only: the sanitizer build checks V over its first half second).
  if (!ictl_support::kShortRuns) {
    EXPECT_LT(tr.position_end, 0.25 * tr.position_start);
    EXPECT_LT(tr.angle_end, 0.25 * tr.angle_start);
  }
  EXPECT_LT(tr.angle_max, M_PI);  // the short way: never past the half turn
  const PoseTrace bad = pose_run<Arm, ReversedRotationalDamping<Arm>>(arm, q0, 0.05);
  std::printf("%s, rotational damping reversed: largest step increase of V %.3g\n", name,
              bad.max_increase);
  EXPECT_GT(bad.max_increase, kIncreaseTolerance * bad.V0);
}

TEST(PoseImpedance, VDoesNotIncreaseOnThePandaFromLargeErrors) {
  expect_the_pose_law_keeps_v("Panda", panda(), panda_start());
}

TEST(PoseImpedance, VDoesNotIncreaseOnThePumaFromLargeErrors) {
  expect_the_pose_law_keeps_v("PUMA 560", puma(), puma_start());
}

// The PUMA's wrist singularity (q5 = 0: the axes of joints 4 and 6 aligned, J = [J^; J_w] of rank
// 5): the pose law's J^-1 is the damped one there, and the command is finite and within its limits
// on the way through, for any velocity and reference; at q5 = 0 itself it reports the singularity.
TEST(PoseImpedance, TheWristSingularityGivesAFiniteBoundedCommand) {
  using Law = PoseLaw<Puma>;
  Law::Options o;
  o.torque_limit << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;  // the PUMA 560's motor limits x gearing
  const Law law(puma(), ictl::PdPotential<double, 3>(Vec3::Constant(200)), pose_gains(puma()),
                puma().dynamic_parameters(), puma().kinematic_parameters(), o);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> sym(-1, 1);
  double worst = 0;
  int singular = 0;
  for (int k = 0; k < 2000; ++k) {
    Law::MeasurementType m;
    m.q = puma_start();
    m.q(4) = k < 1000 ? 0.0 : 1e-4 * (k - 1500);  // on it, then through it
    for (int i = 0; i < 6; ++i) {
      m.qd(i) = 2 * sym(gen);
    }
    const auto ws = puma().workspace(m.q);
    m.x = puma().position(ws);
    m.fe = 20 * Vec3(sym(gen), sym(gen), sym(gen));
    Law::Reference r;
    r.x = m.x + 0.1 * Vec3(sym(gen), sym(gen), sym(gen));
    r.q_d =
        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI * sym(gen), Vec3::UnitZ()).toRotationMatrix() *
                           puma().orientation(ws));
    r.w_d = Vec3(sym(gen), sym(gen), sym(gen));
    const auto out = law.evaluate(m, r, law.initial_state(m));
    ASSERT_TRUE(out.u.allFinite());
    ASSERT_TRUE(out.state_dot.allFinite());
    worst = std::max(worst, out.u.cwiseAbs().cwiseQuotient(o.torque_limit).maxCoeff());
    singular += k < 1000 && out.status == ictl::ControlStatus::singular_jacobian;
  }
  std::printf(
      "through the wrist singularity: largest |u_i| / T_i = %.3g; singular reported %d / 1000\n",
      worst, singular);
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(singular, 1000);
}

// A corrupted pose input (q_d not a unit quaternion, a non-finite w_d or contact moment) gives the
// safe command (gravity with the estimates, within the limits) and a frozen state, as any faulty
// reading does; a q_d within 10 % of unit length is normalised and accepted.
TEST(PoseImpedance, ACorruptedPoseInputGivesTheSafeCommand) {
  using Law = PoseLaw<Puma>;
  Law::Options o;
  o.torque_limit.setConstant(100);
  const Law law(puma(), ictl::PdPotential<double, 3>(Vec3::Constant(200)), pose_gains(puma()),
                puma().dynamic_parameters(), puma().kinematic_parameters(), o);
  Law::MeasurementType m;
  m.q = puma_start();
  m.qd.setConstant(0.1);
  const auto ws = puma().workspace(m.q);
  m.x = puma().position(ws);
  Law::Reference r;
  r.x = m.x;
  r.q_d = Eigen::Quaterniond(puma().orientation(ws));
  const Law::State s = law.initial_state(m);
  ASSERT_EQ(law.evaluate(m, r, s).status, ictl::ControlStatus::ok);
  Law::Reference near = r;
  near.q_d.coeffs() *= 1.05;
  EXPECT_EQ(law.evaluate(m, near, s).status, ictl::ControlStatus::ok);
  auto expect_safe = [&](const Law::MeasurementType& mm, const Law::Reference& rr,
                         const char* what) {
    const auto out = law.evaluate(mm, rr, s);
    EXPECT_EQ(out.status, ictl::ControlStatus::invalid_measurement) << what;
    EXPECT_TRUE(out.u.allFinite()) << what;
    EXPECT_LE(out.u.cwiseAbs().maxCoeff(), 100.0) << what;
    EXPECT_EQ(out.state_dot.cwiseAbs().maxCoeff(), 0.0) << what;
  };
  Law::Reference bad = r;
  bad.q_d.coeffs().setZero();
  expect_safe(m, bad, "q_d = 0");
  bad.q_d.coeffs() *= NAN;
  expect_safe(m, bad, "q_d NaN");
  bad = r;
  bad.q_d.coeffs() *= 2.0;
  expect_safe(m, bad, "|q_d| = 2");
  bad = r;
  bad.w_d(1) = INFINITY;
  expect_safe(m, bad, "w_d infinite");
  Law::MeasurementType mm = m;
  mm.me(2) = NAN;
  expect_safe(mm, r, "m_e NaN");
}

// Each rotational gain is required: unset (NaN), negative, zero or infinite is rejected by name,
// so are (12) on the rotational filter and K_D <= M_d on the rotational rows.
TEST(PoseImpedance, TheRotationalGainsAreValidated) {
  using Law = PoseLaw<Puma>;
  auto make = [](const Law::Gains& g) {
    return ictl_support::rejection([&] {
      Law law(puma(), ictl::PdPotential<double, 3>(Vec3::Constant(200)), g,
              puma().dynamic_parameters(), puma().kinematic_parameters(),
              Law::Options::unclipped());
    });
  };
  ASSERT_EQ(make(pose_gains(puma())), "accepted");
  for (const char* name : {"M_d", "B_d", "K_d", "K_P", "K_D"}) {
    for (const double bad : {double(NAN), -1.0, 0.0, double(INFINITY)}) {
      Law::Gains g = pose_gains(puma());
      auto& r = g.rotation;
      double& v = std::string(name) == "M_d"   ? r.M_d
                  : std::string(name) == "B_d" ? r.B_d
                  : std::string(name) == "K_d" ? r.K_d
                  : std::string(name) == "K_P" ? r.K_P
                                               : r.K_D;
      v = bad;
      EXPECT_NE(make(g).find(std::string("rotation.") + name), std::string::npos)
          << name << " = " << bad << ": " << make(g);
    }
  }
  Law::Gains g = pose_gains(puma());
  g.rotation.B_d = 0.5;  // < sqrt(4 * 10 * 0.2) = 2.83
  EXPECT_NE(make(g).find("condition (12) on the rotation"), std::string::npos) << make(g);
  g = pose_gains(puma());
  g.rotation.K_D = 0.2;  // = M_d
  EXPECT_NE(make(g).find("must exceed rotation.M_d"), std::string::npos) << make(g);
}

}  // namespace
