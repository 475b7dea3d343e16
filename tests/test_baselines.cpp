// The baselines compute their sources' formulas (on hand-built Panda states, each term written
// out here again from the source: the SVD pseudo-inverse of Franka's examples, the inverse
// operational-space inertia of robosuite), keep their own limits, reject unset gains by name and
// allocate nothing; the robot interface filters, limits and counts as libfranka does, and the
// stiffness law's bound on the total torque holds behind it.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <string>

#include "ictl/baselines/clip_layer.hpp"
#include "ictl/baselines/franka_cartesian_impedance.hpp"
#include "ictl/baselines/joint_impedance.hpp"
#include "ictl/baselines/operational_space.hpp"
#include "ictl/controllers/rate_limit.hpp"
#include "ictl/controllers/robot_interface.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/controllers/stiffness_design.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/panda.hpp"
#include "ictl/scenarios/arena_metrics.hpp"
#include "ictl/urdf/load.hpp"
#include "support/allocation_counter.hpp"
#include "support/rejection.hpp"

namespace {

using Panda = ictl::ChainModel<double, 7>;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec7 = Panda::JointVector;
using Mat6x7 = Eigen::Matrix<double, 6, 7>;
using Meas = ictl::PoseMeasurement<double, 7>;
using Ref = ictl::PoseReference<double>;
namespace bl = ictl::baselines;

const Panda& panda() {
  static const Panda p(ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda.urdf",
                                              "panda_link0", "panda_link8"));
  return p;
}

Vec7 ready() {
  Vec7 q;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

// A state near the ready pose, moving, and a target 5 cm and 20 degrees away.
struct Case {
  Meas m;
  Ref ref;
};
Case hand_built(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Case c;
  for (int i = 0; i < 7; ++i) {
    c.m.q(i) = ready()(i) + 0.3 * u(gen);
    c.m.qd(i) = 0.5 * u(gen);
  }
  const auto ws = panda().workspace(c.m.q);
  c.ref.x = panda().position(ws) + Vec3(0.03, -0.04, 0.02);
  const Eigen::Matrix3d R = panda().orientation(ws);
  c.ref.q_d = Eigen::Quaterniond(Eigen::AngleAxisd(0.35, Vec3(1, 2, -1).normalized()) * R);
  return c;
}

Mat6x7 pose_jacobian(const Vec7& q) {
  const auto ws = panda().workspace(q);
  Mat6x7 J;
  J << panda().jacobian(ws), panda().angular_jacobian(ws);
  return J;
}

// Franka's null-space projector as its code computes it: the SVD of J^T, each singular value s
// replaced by s / (s^2 + lambda^2).
Eigen::Matrix<double, 7, 7> franka_projector(const Mat6x7& J, double lambda) {
  const Eigen::Matrix<double, 7, 6> JT = J.transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, 7, 6>> svd(JT, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, 6, 7> S = Eigen::Matrix<double, 6, 7>::Zero();
  for (int i = 0; i < 6; ++i) {
    const double s = svd.singularValues()(i);
    S(i, i) = s / (s * s + lambda * lambda);
  }
  const Eigen::Matrix<double, 6, 7> pinv = svd.matrixV() * S * svd.matrixU().transpose();
  return Eigen::Matrix<double, 7, 7>::Identity() - JT * pinv;
}

// --- B1

TEST(FrankaCartesianImpedance, ComputesTheExampleControllersLaw) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  const B1 law(panda(), B1::franka_ros2(ready()));
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Case c = hand_built(seed);
    B1::State s = law.initial_state(c.m);
    // The target filter is off in franka_ros2: the target is the reference from the first tick on.
    s.segment<3>(7) = c.ref.x;
    s.tail<4>() = c.ref.q_d.coeffs();
    const auto out = law.tick(c.m, c.ref, s, 1e-3);

    const auto ws = panda().workspace(c.m.q);
    const Mat6x7 J = pose_jacobian(c.m.q);
    Eigen::Quaterniond q(panda().orientation(ws));
    if (c.ref.q_d.coeffs().dot(q.coeffs()) < 0) {
      q.coeffs() *= -1;
    }
    const Eigen::Quaterniond qe = q.inverse() * c.ref.q_d;
    Vec6 e;
    e << panda().position(ws) - c.ref.x, -(panda().orientation(ws) * qe.vec());
    Vec6 K;
    K << 150, 150, 150, 10, 10, 10;
    const Vec6 D = 2 * K.cwiseSqrt();
    const Vec7 tau_task = J.transpose() * (-K.cwiseProduct(e) - D.cwiseProduct(J * c.m.qd));
    const Vec7 tau_null =
        franka_projector(J, 0.2) * (20 * (ready() - c.m.q) - 2 * std::sqrt(20.0) * c.m.qd);
    const Vec7 expected = tau_task + tau_null + panda().coriolis(ws, c.m.qd);
    EXPECT_LT((out.u - expected).norm(), 1e-9 * (1 + expected.norm())) << "seed " << seed;
    EXPECT_LT((out.e - e).norm(), 1e-12);
    EXPECT_EQ(out.status, ictl::ControlStatus::ok);
    // The error's rotational part has norm sin(angle / 2): 0.35 rad.
    EXPECT_NEAR(out.e.tail<3>().norm(), std::sin(0.35 / 2), 1e-12);
  }
}

TEST(FrankaCartesianImpedance, FrankaRosClampsTheRateAndFiltersTheTarget) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const B1 law(panda(), B1::franka_ros(ready(), T));
  const Case c = hand_built(3);
  B1::State s = law.initial_state(c.m);
  const Vec3 x0 = s.segment<3>(7);
  s.head<7>() = Vec7::Constant(0.2);  // the last command
  const auto out = law.tick(c.m, c.ref, s, 1e-3);
  // The law acts on the filtered target, the measured pose at the start: no pose error.
  EXPECT_LT(out.e.norm(), 1e-12);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(out.u(i), 0.2 + std::max(-1.0, std::min(1.0, out.u_law(i) - 0.2)), 1e-15);
  }
  EXPECT_GT((out.u - out.u_law).cwiseAbs().maxCoeff(), 0.1) << "the clamp must act here";
  EXPECT_LT((s.head<7>() - out.u).norm(), 1e-15);
  EXPECT_LT((s.segment<3>(7) - (0.005 * c.ref.x + 0.995 * x0)).norm(), 1e-15);
  // The effort clamp: a last command beyond T is brought back within it.
  B1::State s2 = law.initial_state(c.m);
  s2.head<7>() = 2 * T;
  EXPECT_TRUE((law.tick(c.m, c.ref, s2, 1e-3).u.cwiseAbs().array() <= T.array()).all());
}

// --- B2

TEST(OperationalSpaceControl, ComputesRobosuitesOsc) {
  using B2 = bl::OperationalSpaceControl<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const B2 law(panda(), B2::robosuite(ready(), Vec7::Constant(1e9)));
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Case c = hand_built(seed);
    const auto out = law.evaluate(c.m, c.ref, B2::State());
    const auto ws = panda().workspace(c.m.q);
    const Mat6x7 J = pose_jacobian(c.m.q);
    const Eigen::Matrix<double, 7, 7> Mq = panda().inertia(ws);
    const Eigen::Matrix<double, 7, 7> Minv = Mq.inverse();
    const Eigen::Matrix3d R = panda().orientation(ws), Rd = c.ref.q_d.toRotationMatrix();
    Vec3 eo = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      eo += 0.5 * R.col(i).cross(Rd.col(i));
    }
    const Vec6 v = J * c.m.qd;
    const double kp = 150, kd = 2 * std::sqrt(150.0), kj = 10;
    const Vec3 F = kp * (c.ref.x - panda().position(ws)) - kd * v.head<3>();
    const Vec3 Tq = kp * eo - kd * v.tail<3>();
    const Eigen::Matrix<double, 6, 6> Linv = J * Minv * J.transpose();
    // Well conditioned here: the truncated pseudo-inverses are the inverses.
    const Eigen::Matrix3d Lp = Linv.topLeftCorner<3, 3>().inverse();
    const Eigen::Matrix3d Lo = Linv.bottomRightCorner<3, 3>().inverse();
    const Eigen::Matrix<double, 6, 6> L = Linv.inverse();
    Vec6 wrench;
    wrench << Lp * F, Lo * Tq;
    const Eigen::Matrix<double, 7, 7> Nm =
        Eigen::Matrix<double, 7, 7>::Identity() - Minv * J.transpose() * L * J;
    const Vec7 expected =
        J.transpose() * wrench + panda().coriolis(ws, c.m.qd) + panda().gravity(ws) +
        Nm.transpose() * Mq * (kj * (ready() - c.m.q) - 2 * std::sqrt(kj) * c.m.qd);
    EXPECT_LT((out.u - expected).norm(), 1e-8 * (1 + expected.norm())) << "seed " << seed;
    // robosuite's error is sin(angle) along the axis.
    EXPECT_NEAR(out.e.tail<3>().norm(), std::sin(0.35), 1e-12);
  }
  // The robot's clip.
  const B2 clipped(panda(), B2::robosuite(ready(), T));
  Case far = hand_built(5);
  far.ref.x += Vec3(2.0, 0, 0);
  const auto out = clipped.evaluate(far.m, far.ref, B2::State());
  EXPECT_TRUE((out.u.cwiseAbs().array() <= T.array()).all());
  EXPECT_GT((out.u_law.cwiseAbs() - T).maxCoeff(), 0) << "the demand must exceed T here";
}

TEST(OperationalSpaceControl, DropsTheSmallEigenvaluesOfLambdaInverse) {
  const Eigen::Matrix3d V = Eigen::AngleAxisd(0.7, Vec3(1, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Matrix3d A = V * Vec3(2.0, 1e-5, 0.5).asDiagonal() * V.transpose();
  const Eigen::Matrix3d P = bl::truncated_inverse<double, 3>(A, 2.5e-4);
  const Eigen::Matrix3d expected = V * Vec3(0.5, 0.0, 2.0).asDiagonal() * V.transpose();
  EXPECT_LT((P - expected).norm(), 1e-9);
}

// --- B3

TEST(JointImpedance, ComputesLibfrankasExampleAndItsLimitRate) {
  using B3 = bl::JointImpedance<Panda>;
  const B3 law(panda(), B3::libfranka());
  Vec7 K, D;
  K << 600, 600, 600, 600, 250, 150, 50;
  D << 50, 50, 50, 50, 30, 25, 15;
  const Case c = hand_built(7);
  B3::Reference r;
  r.q_d = c.m.q + Vec7::Constant(0.01);
  B3::State s = Vec7::Constant(1.0);
  const auto out = law.tick(c.m, r, s, 1e-3);
  const Vec7 expected = K.cwiseProduct(r.q_d - c.m.q) - D.cwiseProduct(c.m.qd) +
                        panda().coriolis(panda().workspace(c.m.q), c.m.qd);
  EXPECT_LT((out.u_law - expected).norm(), 1e-12);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(out.u(i), 1.0 + std::max(-0.999999, std::min(0.999999, expected(i) - 1.0)), 1e-15);
  }
  EXPECT_LT((s - out.u).norm(), 1e-15);
}

// --- B4

TEST(ClipLayer, ClipsTheErrorRepelsFromLimitsClampsAndClips) {
  using B4 = bl::ClipLayer<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  B4::Gains g = B4::crisp(ready(), T);
  g.max_step = std::numeric_limits<double>::infinity();  // the law alone first
  const B4 law(panda(), g);
  Case c = hand_built(9);
  c.m.q(3) = panda().lower_limits()(3) + 0.04;  // 0.06 rad into joint 4's band
  c.m.q(5) = panda().upper_limits()(5) - 0.09;
  c.ref.x += Vec3(0.3, -0.05, 0);  // beyond the 0.1 m clip in x
  B4::State s = Vec7::Zero();
  const auto out = law.tick(c.m, c.ref, s, 1e-3);
  const auto ws = panda().workspace(c.m.q);
  const Mat6x7 J = pose_jacobian(c.m.q);
  Vec6 e;
  e << (panda().position(ws) - c.ref.x).cwiseMax(-0.1).cwiseMin(0.1),
      (-ictl::orientation_error(c.ref.q_d, Eigen::Quaterniond(panda().orientation(ws))))
          .cwiseMax(-0.5)
          .cwiseMin(0.5);
  EXPECT_DOUBLE_EQ(e(0), -0.1);
  Vec6 K;
  K << 500, 500, 500, 30, 30, 30;
  Vec7 rep = Vec7::Zero();
  rep(3) = 5 * (1 - 0.04 / 0.1);
  rep(5) = -5 * (1 - 0.09 / 0.1);
  EXPECT_LT((law.limit_repulsion(c.m.q) - rep).norm(), 1e-12);
  const Vec7 expected =
      J.transpose() * (-K.cwiseProduct(e) - 2 * K.cwiseSqrt().cwiseProduct(J * c.m.qd)) +
      franka_projector(J, 0.2) * (1.0 * (ready() - c.m.q) - 2.0 * c.m.qd) + rep +
      panda().coriolis(ws, c.m.qd);
  EXPECT_LT((out.u_law - expected).norm(), 1e-9 * (1 + expected.norm()));
  // The clamp: 0.5 N m per tick from the last command, then the clip to T.
  const B4 crisp(panda(), B4::crisp(ready(), T));
  B4::State s2 = Vec7::Constant(-0.3);
  const auto out2 = crisp.tick(c.m, c.ref, s2, 1e-3);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(out2.u(i), -0.3 + std::max(-0.5, std::min(0.5, out2.u_law(i) + 0.3)), 1e-15);
  }
}

// --- The robot interface

// A controller sending a set command, without gravity (the robot adds it).
struct SetCommand {
  using Scalar = double;
  static constexpr int N = 7, kStateSize = 0;
  [[maybe_unused]] static constexpr int M = 3;  // read by the interface's template
  static constexpr bool kGravityByRobot = true;
  using State = Eigen::Matrix<double, 0, 1>;
  using MeasurementType = Meas;
  using Reference = Ref;
  struct Output {
    Vec7 u = Vec7::Zero();
    State state_dot;
    ictl::ControlStatus status = ictl::ControlStatus::ok;
  };
  Vec7* command;
  State initial_state(const Meas& /*m*/) const { return State(); }
  Output evaluate(const Meas& /*m*/, const Ref& /*r*/, const State& /*s*/) const noexcept {
    Output o;
    o.u = *command;
    return o;
  }
  template <class Row>
  void record(const Output& /*o*/, const State& /*s*/, Row& /*row*/) const {}
};

TEST(RobotInterface, FiltersLimitsAddsGravityAndCountsAsLibfranka) {
  const Vec7 T = ictl::chains::panda_torque_limits();
  Vec7 command = Vec7::Zero();
  const SetCommand c{&command};
  ictl::RobotInterfaceSettings<double, 7> rs;
  rs.torque_limits = T;
  const ictl::RobotTorqueInterface<SetCommand, Panda> filtered(c, panda(), rs);
  EXPECT_NEAR(filtered.filter_gain(), 1e-3 / (1e-3 + 1 / (2 * M_PI * 100)), 1e-15);
  EXPECT_NEAR(filtered.filter_gain(), 0.386, 5e-4);
  rs.limit_rate = true;
  const ictl::RobotTorqueInterface<SetCommand, Panda> limited(c, panda(), rs);
  rs.cutoff_frequency = 1000;
  rs.limit_rate = false;
  const ictl::RobotTorqueInterface<SetCommand, Panda> raw(c, panda(), rs);
  EXPECT_EQ(raw.filter_gain(), 1.0);

  const Case k = hand_built(2);
  const Vec7 g = panda().gravity(panda().workspace(k.m.q));
  command = Vec7::Zero();
  command(1) = 10;  // a 10 N m step: 10^4 N m/s
  auto s = filtered.initial_state(k.m);
  auto out = filtered.tick(k.m, k.ref, s, 1e-3);
  EXPECT_NEAR(out.u_robot(1), 10 * filtered.filter_gain(), 1e-12);
  EXPECT_LT((out.u - (g + out.u_robot)).norm(), 1e-12);
  EXPECT_EQ(out.events, ictl::kTorqueDiscontinuity);
  out = filtered.tick(k.m, k.ref, s, 1e-3);  // the same command again: no jump
  EXPECT_EQ(out.events, 0);
  EXPECT_NEAR(out.u_robot(1), 10 * (1 - std::pow(1 - filtered.filter_gain(), 2)), 1e-12);

  auto sl = limited.initial_state(k.m);
  out = limited.tick(k.m, k.ref, sl, 1e-3);
  EXPECT_NEAR(out.u_robot(1), 0.999999, 1e-12);  // (1000 - 1e-3) N m/s x 1 ms
  EXPECT_TRUE(out.robot_limited);
  EXPECT_EQ(out.events, ictl::kTorqueDiscontinuity) << "counted before any limiter";

  // The total beyond T: the event, the torque still applied (the plant clips).
  command(1) = 100;
  auto sr = raw.initial_state(k.m);
  out = raw.tick(k.m, k.ref, sr, 1e-3);
  EXPECT_EQ(out.events, ictl::kTorqueDiscontinuity | ictl::kTorqueRange);
  EXPECT_NEAR(out.u(1), g(1) + 100, 1e-12);
  // A non-finite command: the event, the last tau_J_d held.
  command(1) = std::numeric_limits<double>::quiet_NaN();
  out = raw.tick(k.m, k.ref, sr, 1e-3);
  EXPECT_TRUE(out.events & ictl::kNonFiniteCommand);
  EXPECT_NEAR(out.u_robot(1), 100, 1e-12);
  EXPECT_TRUE(out.u.allFinite());
}

// The stiffness law designed against T with g(q) in its budget ([SS] (22), B_g) keeps the total
// torque within T behind the robot's low-pass and limitRate, on readings that jump anywhere in the
// workspace from tick to tick; it sends u - g(q), which the robot adds back.
TEST(RobotInterface, TheStiffnessLawsTotalStaysWithinTBehindTheRobot) {
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Law = ictl::SaturatingStiffnessController<Panda, Sat, SatD>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const auto env = ictl::stiffness_envelope<double, 7, 3>(
      T, panda().gravity_bound(), panda().jacobian_bound(), ictl::StiffnessForm::sp_sd,
      Vec3(1, 1, 1), Vec3::Constant(0.3), 0.01, 1.0);
  Law::Gains lg;
  lg.K_P = Vec3::Constant(1000);
  lg.K_D = Vec3::Constant(60);
  lg.T = T;
  lg.null_damping = 2;
  lg.null_bound = 1;
  const std::array<Sat, 3> sp = {Sat(0.9 * env.M_P(0), env.M_P(0)),
                                 Sat(0.9 * env.M_P(1), env.M_P(1)),
                                 Sat(0.9 * env.M_P(2), env.M_P(2))};
  const std::array<SatD, 3> sd = {SatD(env.M_D(0)), SatD(env.M_D(1)), SatD(env.M_D(2))};
  const Law law(panda(), lg, sp, sd);
  ictl::RobotInterfaceSettings<double, 7> rs;
  rs.torque_limits = T;
  rs.limit_rate = true;
  // The law alone, and under the library's rate limit on the command without gravity.
  using Sent = ictl::GravityByRobot<Law, Panda>;
  const ictl::RateLimited<Sent> limited(Sent(law, panda()), Vec7::Constant(1000), 1e-3);
  auto check = [&](const auto& robot, const char* which) {
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(0, 1);
    Meas m;
    m.q = ready();
    auto s = robot.initial_state(m);
    double worst = 0, worst_sent = 0;
    for (int k = 0; k < 20000; ++k) {
      for (int i = 0; i < 7; ++i) {
        m.q(i) = panda().lower_limits()(i) +
                 (panda().upper_limits()(i) - panda().lower_limits()(i)) * u(gen);
        m.qd(i) = 4 * (u(gen) - 0.5);
      }
      Law::Reference ref;
      ref.x = Vec3(0.5 * u(gen), 0.5 * (u(gen) - 0.5), 0.8 * u(gen));
      const auto out = robot.tick(m, ref, s, 1e-3);
      worst = std::max(worst, out.u.cwiseQuotient(T).cwiseAbs().maxCoeff());
      worst_sent = std::max(
          worst_sent, out.u_sent.cwiseAbs().cwiseQuotient(T - panda().gravity_bound()).maxCoeff());
      ASSERT_EQ(out.events & ictl::kTorqueRange, 0) << which << ", tick " << k;
    }
    EXPECT_LE(worst, 1.0) << which;
    EXPECT_LE(worst_sent, 1.0) << which;  // |u - g| <= T - B_g: the law's part within its budget
    EXPECT_GT(worst, 0.5) << which << ": the readings must load the joints";
  };
  check(ictl::RobotTorqueInterface<Law, Panda>(law, panda(), rs), "the law");
  check(ictl::RobotTorqueInterface<ictl::RateLimited<Sent>, Panda>(limited, panda(), rs),
        "the law under RateLimited");
}

// --- The comparison's figures, on known traces

TEST(ArenaMetrics, ComputesEveryFigureOnAKnownTrace) {
  const Vec7 T = ictl::chains::panda_torque_limits();
  ictl::scenarios::ArenaTargets x;
  x.force = 8.0;
  ictl::scenarios::ArenaMetrics metrics(T, x);
  // 3 s at 1 ms: free until 1 s (position error 2 mm, then 4 mm after 0.5 s), then in contact:
  // 20 N for 0.2 s, 10 N after. Joint 5 (T = 12) commanded 6 N m, 13 N m once at 0.5 s; the sent
  // command jumps by 2 N m once; every tenth tick limited; one event at 2 s.
  const int n = 3000;
  for (int k = 0; k < n; ++k) {
    ictl::scenarios::ArenaTick t;
    t.t = k * 1e-3;
    t.u_demand(4) = k == 500 ? 13.0 : 6.0;
    t.u_sent(4) = k >= 1500 ? 3.0 : 1.0;
    t.qd(4) = 0.5;
    t.limited = k % 10 == 0;
    t.events = k == 2000 ? ictl::kTorqueRange : 0;
    t.position_error = k < 500 ? 0.002 : 0.004;
    t.angle_error = k == 100 ? 0.3 : 0.1;
    t.tilt = 0.05;
    t.force = k < 1000 ? 0.0 : (k < 1200 ? 20.0 : 10.0);
    metrics.add(t);
  }
  const auto f = metrics.figures();
  EXPECT_EQ(f.ticks, n);
  EXPECT_NEAR(f.max_u_over_T, 13.0 / 12.0, 1e-12);
  EXPECT_EQ(f.samples_at_limit, 1);
  EXPECT_NEAR(f.max_rate, 2.0 / 1e-3, 1e-6);  // the 1 -> 3 N m jump (the first tick's 1 N m too)
  EXPECT_NEAR(f.clip_fraction, 0.1, 1e-12);
  EXPECT_EQ(f.stop_events, 1);
  EXPECT_NEAR(f.pose_rms, std::sqrt((500 * 4e-6 + 500 * 16e-6) / 1000), 1e-12);  // free ticks only
  EXPECT_NEAR(f.pose_max, 0.004, 1e-15);
  EXPECT_NEAR(f.angle_max, 0.3, 1e-15);
  EXPECT_NEAR(f.force_peak, 20.0, 1e-15);
  EXPECT_NEAR(f.force_final, 10.0, 1e-12);
  EXPECT_NEAR(f.force_overshoot, 100.0, 1e-9);
  EXPECT_NEAR(f.settling_time, 0.199, 1e-9);  // the last tick off by more than 5 %: 1.199 s
  EXPECT_NEAR(f.force_error, 2.0, 1e-12);
  // effort: (1^2 for 1.5 s + 3^2 for 1.5 s); energy: |u qd| = 0.5 and 1.5 for 1.5 s each.
  EXPECT_NEAR(f.effort, 1.5 * 1 + 1.5 * 9, 1e-9);
  EXPECT_NEAR(f.energy, 1.5 * 0.5 + 1.5 * 1.5, 1e-9);
  EXPECT_FALSE(f.diverged);
}

TEST(ArenaMetrics, AStepSettlesOnThePositionErrorAndAMissedContactIsAForceError) {
  const Vec7 T = ictl::chains::panda_torque_limits();
  ictl::scenarios::ArenaTargets x;
  x.force = 4.0;  // designed for, never reached: no contact at all
  x.step_time = 0.5;
  x.step_size = 0.4;
  ictl::scenarios::ArenaMetrics metrics(T, x);
  for (int k = 0; k < 2000; ++k) {
    ictl::scenarios::ArenaTick t;
    t.t = k * 1e-3;
    t.position_error = t.t < 0.5 ? 0.0 : 0.4 * std::exp(-(t.t - 0.5) / 0.1);
    metrics.add(t);
  }
  const auto f = metrics.figures();
  // 0.4 exp(-s / 0.1) <= 0.02 from s = 0.1 ln 20 = 0.2996 s on: the last tick out is 0.299 s.
  EXPECT_NEAR(f.settling_time, 0.299, 1e-9);
  EXPECT_NEAR(f.force_error, -4.0, 1e-15);
  EXPECT_TRUE(std::isnan(f.force_overshoot));
}

// --- Validation and allocation

TEST(Baselines, RejectUnsetAndInvalidGainsByName) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  using B2 = bl::OperationalSpaceControl<Panda>;
  using B3 = bl::JointImpedance<Panda>;
  using B4 = bl::ClipLayer<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  EXPECT_REJECTED(B1(panda(), B1::Gains()), "K");
  B1::Gains g1 = B1::franka_ros(ready(), T);
  g1.target_filter = 0;
  EXPECT_REJECTED(B1(panda(), g1), "target_filter");
  g1 = B1::franka_ros(ready(), T);
  g1.D(4) = -1;
  EXPECT_REJECTED(B1(panda(), g1), "D[5]");
  B2::Gains g2 = B2::robosuite(ready(), T);
  g2.k_j = ictl::detail::unset<double>();
  EXPECT_REJECTED(B2(panda(), g2), "k_j was not set");
  B3::Gains g3 = B3::libfranka();
  g3.max_step = 0;
  EXPECT_REJECTED(B3(panda(), g3), "max_step");
  B4::Gains g4 = B4::crisp(ready(), T);
  g4.limit_band = ictl::detail::unset<double>();
  EXPECT_REJECTED(B4(panda(), g4), "limit_band");
}

// Every new setting of the real-time path, at NaN, Inf, 0, a negative and a huge value: rejected by
// name at construction, or (Inf where it means "none", a huge cut-off) accepted with that meaning.
TEST(Baselines, RejectNonFiniteZeroAndNegativeSettingsAndAcceptTheirOffValues) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  using B2 = bl::OperationalSpaceControl<Panda>;
  using B3 = bl::JointImpedance<Panda>;
  using B4 = bl::ClipLayer<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf}) {
    B1::Gains g = B1::franka_ros(ready(), T);
    g.K(0) = bad;
    EXPECT_REJECTED(B1(panda(), g), "K");
    g = B1::franka_ros(ready(), T);
    g.q_n(2) = bad;
    EXPECT_REJECTED(B1(panda(), g), "q_n");
    B2::Gains g2 = B2::robosuite(ready(), T);
    g2.kd(5) = bad;
    EXPECT_REJECTED(B2(panda(), g2), "kd");
    g2 = B2::robosuite(ready(), T);
    g2.eigen_floor = bad;
    EXPECT_REJECTED(B2(panda(), g2), "eigen_floor");
    B4::Gains g4 = B4::crisp(ready(), T);
    g4.T(3) = bad;  // the clip layer's clip must be a number
    EXPECT_REJECTED(B4(panda(), g4), "T");
    g4 = B4::crisp(ready(), T);
    g4.error_clip_rotation = bad;
    EXPECT_REJECTED(B4(panda(), g4), "error_clip_rotation");
  }
  for (const double bad : {nan, 0.0, -1.0}) {
    B1::Gains g = B1::franka_ros(ready(), T);
    g.delta_tau_max = bad;
    EXPECT_REJECTED(B1(panda(), g), "delta_tau_max");
    g = B1::franka_ros(ready(), T);
    g.lambda = bad;
    EXPECT_REJECTED(B1(panda(), g), "lambda");
    g = B1::franka_ros(ready(), T);
    g.T(6) = bad;
    EXPECT_REJECTED(B1(panda(), g), "T[7]");
    B3::Gains g3 = B3::libfranka();
    g3.max_step = bad;
    EXPECT_REJECTED(B3(panda(), g3), "max_step");
    EXPECT_REJECTED(B3(panda(), B3::libfranka(), bad), "period");
  }
  EXPECT_REJECTED(B3(panda(), B3::libfranka(), 2.0), "period");  // beyond longest_period
  B1::Gains g = B1::franka_ros(ready(), T);
  g.target_filter = 1.5;
  EXPECT_REJECTED(B1(panda(), g), "target_filter");
  g.target_filter = nan;
  EXPECT_REJECTED(B1(panda(), g), "target_filter");
  g = B1::franka_ros(ready(), T);
  g.D(0) = -1;
  EXPECT_REJECTED(B1(panda(), g), "D[1]");
  // Inf as "none": no rate clamp, no effort clamp; huge gains are numbers like any other.
  EXPECT_NO_THROW(B1(panda(), B1::franka_ros2(ready())));
  B3::Gains g3 = B3::libfranka();
  g3.max_step = inf;
  g3.K.setConstant(1e12);
  EXPECT_NO_THROW(B3(panda(), g3));
}

TEST(RobotInterface, RejectsInvalidSettingsByNameAndAHugeCutoffMeansNoFilter) {
  Vec7 command = Vec7::Zero();
  const SetCommand c{&command};
  using I = ictl::RobotTorqueInterface<SetCommand, Panda>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ictl::RobotInterfaceSettings<double, 7> good;
  good.torque_limits = ictl::chains::panda_torque_limits();
  EXPECT_REJECTED(I(c, panda(), ictl::RobotInterfaceSettings<double, 7>()), "torque_limits");
  for (const double bad : {nan, inf, 0.0, -1.0}) {
    auto s = good;
    s.cutoff_frequency = bad;
    EXPECT_REJECTED(I(c, panda(), s), "cutoff_frequency");
    s = good;
    s.max_rate(2) = bad;
    EXPECT_REJECTED(I(c, panda(), s), "max_rate");
    s = good;
    s.torque_limits(4) = bad;
    EXPECT_REJECTED(I(c, panda(), s), "torque_limits");
    s = good;
    s.dt = bad;
    EXPECT_REJECTED(I(c, panda(), s), "dt");
  }
  auto s = good;
  s.dt = 2.0;
  EXPECT_REJECTED(I(c, panda(), s), "dt");
  s = good;
  s.cutoff_frequency = 1e12;
  EXPECT_EQ(I(c, panda(), s).filter_gain(), 1.0);
  // A tick of NaN length: the controller's own policy (invalid_period), the command still finite.
  const I robot(c, panda(), good);
  const Case k = hand_built(4);
  auto st = robot.initial_state(k.m);
  command.setConstant(0.5);
  const auto out = robot.tick(k.m, k.ref, st, nan);
  EXPECT_EQ(out.status, ictl::ControlStatus::invalid_period);
  EXPECT_TRUE(out.u.allFinite());
}

// A faulty reading (NaN joint velocity): every baseline holds its last command (OSC, without a
// state, sends gravity compensation alone) with status non_finite, never a NaN.
TEST(Baselines, AFaultyReadingHoldsTheLastCommand) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  using B2 = bl::OperationalSpaceControl<Panda>;
  using B3 = bl::JointImpedance<Panda>;
  using B4 = bl::ClipLayer<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  Case c = hand_built(6);
  c.m.qd(3) = std::numeric_limits<double>::quiet_NaN();
  const Vec7 last = Vec7::Constant(0.7);
  const B1 b1(panda(), B1::franka_ros(ready(), T));
  auto s1 = b1.initial_state(c.m);
  s1.head<7>() = last;
  const auto o1 = b1.tick(c.m, c.ref, s1, 1e-3);
  EXPECT_EQ(o1.status, ictl::ControlStatus::non_finite);
  EXPECT_EQ(o1.u, last);
  const B3 b3(panda(), B3::libfranka());
  B3::State s3 = last;
  B3::Reference r3;
  r3.q_d = ready();
  const auto o3 = b3.tick(c.m, r3, s3, 1e-3);
  EXPECT_EQ(o3.status, ictl::ControlStatus::non_finite);
  EXPECT_EQ(o3.u, last);
  const B4 b4(panda(), B4::crisp(ready(), T));
  B4::State s4 = last;
  const auto o4 = b4.tick(c.m, c.ref, s4, 1e-3);
  EXPECT_EQ(o4.status, ictl::ControlStatus::non_finite);
  EXPECT_EQ(o4.u, last);
  const B2 b2(panda(), B2::robosuite(ready(), T));
  const auto o2 = b2.evaluate(c.m, c.ref, B2::State());
  EXPECT_EQ(o2.status, ictl::ControlStatus::non_finite);
  EXPECT_LT((o2.u - panda().gravity(panda().workspace(c.m.q))).norm(), 1e-12);
}

TEST(Baselines, TickWithoutAllocating) {
  using B1 = bl::FrankaCartesianImpedance<Panda>;
  using B2 = bl::OperationalSpaceControl<Panda>;
  using B3 = bl::JointImpedance<Panda>;
  using B4 = bl::ClipLayer<Panda>;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const B1 b1(panda(), B1::franka_ros(ready(), T));
  const B2 b2(panda(), B2::robosuite(ready(), T));
  const B3 b3(panda(), B3::libfranka());
  const B4 b4(panda(), B4::crisp(ready(), T));
  ictl::RobotInterfaceSettings<double, 7> rs;
  rs.torque_limits = T;
  rs.limit_rate = true;
  const ictl::RobotTorqueInterface<B1, Panda> robot(b1, panda(), rs);
  const Case c = hand_built(11);
  auto s1 = robot.initial_state(c.m);
  B2::State s2;
  B3::State s3 = B3::State::Zero();
  B4::State s4 = B4::State::Zero();
  B3::Reference r3;
  r3.q_d = ready();
  double sum = 0;
  ictl_support::AllocationScope scope;
  for (int k = 0; k < 10; ++k) {
    sum += ictl::step(robot, c.m, c.ref, s1, 1e-3).u.sum();
    sum += ictl::step(b2, c.m, c.ref, s2, 1e-3).u.sum();
    sum += ictl::step(b3, c.m, r3, s3, 1e-3).u.sum();
    sum += ictl::step(b4, c.m, c.ref, s4, 1e-3).u.sum();
  }
  EXPECT_EQ(scope.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
