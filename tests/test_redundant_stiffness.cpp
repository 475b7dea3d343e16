// The saturating stiffness law on a redundant arm (the Franka Panda, n = 7 > m = 3): the bound
// |u_i| < T_i holds at 10^5 random states with the null-space term on, for designs that meet (22)
// with its bound (the torque envelope's among them); the term's damping only removes energy (V of
// (29) does not increase, and does with its sign flipped); the torque-rate limit keeps |du/dt| <= r
// and the bound; the Panda's identified friction reproduces the published values.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ictl/controllers/pose_stiffness.hpp"
#include "ictl/controllers/rate_limit.hpp"
#include "ictl/ictl.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/panda.hpp"
#include "ictl/urdf/load.hpp"
#include "support/puma.hpp"
#include "support/rejection.hpp"
#include "support/run_length.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Panda = ictl::ChainModel<double, 7>;
using Vec7 = Panda::JointVector;
using Sat = ictl::LinearTanhSaturation<double>;
using SatD = ictl::HardSaturation<double>;
using Law = ictl::SaturatingStiffnessController<Panda, Sat, SatD>;

const Panda& panda() {
  static const Panda p(ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda.urdf",
                                              "panda_link0", "panda_link8"));
  return p;
}

// The gains most tests here start from: K_P = 1000 N/m, K_D = 60 N s/m, the Panda's limits.
Law::Gains panda_gains() {
  Law::Gains g;
  g.K_P = Vec3(1000, 1000, 1000);
  g.K_D = Vec3(60, 60, 60);
  g.T = ictl::chains::panda_torque_limits();
  return g;
}

std::array<Sat, 3> sp(const Vec3& M) {
  return {Sat(0.9 * M(0), M(0)), Sat(0.9 * M(1), M(1)), Sat(0.9 * M(2), M(2))};
}
std::array<SatD, 3> sd(const Vec3& M) { return {SatD(M(0)), SatD(M(1)), SatD(M(2))}; }

// P tau_0 written out as docs/theory.md states it: the projector I - J^T (J J^T + mu^2 I)^-1 J with
// mu^2 = 1e-12 ||J||_F^2, as a dense matrix (the library solves instead).
Vec7 projected(const Eigen::Matrix<double, 3, 7>& J, const Vec7& tau0) {
  const Eigen::Matrix3d A =
      J * J.transpose() + 1e-12 * J.squaredNorm() * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 7, 7> P =
      Eigen::Matrix<double, 7, 7>::Identity() - J.transpose() * A.inverse() * J;
  return P * tau0;
}

TEST(RedundantStiffness, TheBoundHoldsWithTheNullSpaceTermAtTenToTheFiveStates) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const Vec7 T = ictl::chains::panda_torque_limits();
  double worst = 0;
  int clipped = 0;
  for (int d = 0; d < 50; ++d) {
    Law::Gains g;
    g.K_P = Vec3(500 + 3000 * unit(gen), 500 + 3000 * unit(gen), 500 + 3000 * unit(gen));
    g.K_D = Vec3(10 + 200 * unit(gen), 10 + 200 * unit(gen), 10 + 200 * unit(gen));
    g.T = T;
    g.form = d % 2 ? ictl::StiffnessForm::spd : ictl::StiffnessForm::sp_sd;
    g.null_damping = 1 + 20 * unit(gen);
    g.posture_stiffness = d % 3 ? 0.0 : 50 * unit(gen);
    g.null_bound = 0.5 + 3 * unit(gen);
    // Saturation bounds scaled to (0.5 ... 0.999) of u_M with the null-space bound in it.
    const Vec7 headroom = (T - panda().gravity_bound() - Vec7::Constant(g.null_bound))
                              .cwiseQuotient(panda().jacobian_bound().cwiseMax(1e-300));
    const double u_M = headroom.minCoeff();
    Vec3 MP(unit(gen) + 0.1, unit(gen) + 0.1, unit(gen) + 0.1), MD(unit(gen), unit(gen), unit(gen));
    MD = MD.cwiseMax(0.01);
    const double demand = g.form == ictl::StiffnessForm::sp_sd ? (MP + MD).norm() : MP.norm();
    double scale = (0.5 + 0.499 * unit(gen)) * u_M / demand;
    if (d < 2) {  // the torque envelope's own design (ictl_tune's), SP-SD and SPD
      const auto env = ictl::stiffness_envelope<double, 7, 3>(
          T, panda().gravity_bound(), panda().jacobian_bound(), g.form, Vec3(1, 1, 2),
          Vec3::Constant(0.3), 0.01, g.null_bound);
      MP = env.M_P;
      MD = g.form == ictl::StiffnessForm::sp_sd ? env.M_D : Vec3::Constant(3.0);
      scale = 1;
    }
    const Law law(panda(), g, sp(MP * scale), sd(MD * scale));
    ASSERT_TRUE(law.design().sufficient());
    for (int k = 0; k < 2000; ++k) {
      Law::MeasurementType m;
      for (int i = 0; i < 7; ++i) {
        m.q(i) = panda().lower_limits()(i) +
                 (panda().upper_limits()(i) - panda().lower_limits()(i)) * unit(gen);
        m.qd(i) = 3 * sym(gen);
      }
      const auto w = panda().workspace(m.q);
      m.x = panda().position(w) + 0.02 * Vec3(sym(gen), sym(gen), sym(gen));
      ictl::TaskReference<double, 3> r;
      r.x = m.x + 0.3 * Vec3(sym(gen), sym(gen), sym(gen));
      const auto out = law.evaluate(m, r, {});
      const Eigen::Matrix<double, 3, 7> J = panda().jacobian(w);
      Vec7 tau0 = -g.null_damping * m.qd - g.posture_stiffness * m.q;
      if (tau0.norm() > g.null_bound) {
        tau0 *= g.null_bound / tau0.norm();
      }
      const Vec7 u = J.transpose() * out.u_x + panda().gravity(w) + projected(J, tau0);
      worst = std::max(worst, u.cwiseAbs().cwiseQuotient(T).maxCoeff());
      clipped += (u - out.u).norm() > 1e-9 * (1 + u.norm());
    }
  }
  std::printf(
      "10^5 states, null-space term on: max |u_i| / T_i = %.4f before the law's clip, "
      "which engaged %d times\n",
      worst, clipped);
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(clipped, 0);
}

// The law with the sign of its null-space damping flipped (+k_N P qd): a mutant that must be
// caught.
struct FlippedNull : Law {
  using Law::Law;
  Output evaluate(const MeasurementType& m, const Reference& r, const State& s) const noexcept {
    Output out = Law::evaluate(m, r, s);
    const auto w = panda().workspace(m.q);
    Vec7 tau0 = -gains().null_damping * m.qd;
    if (tau0.norm() > gains().null_bound) {
      tau0 *= gains().null_bound / tau0.norm();
    }
    out.u -= 2 * projected(panda().jacobian(w), tau0);
    return out;
  }
};

// A set point in free space from a configuration with self-motion: V of (29) (kinetic energy plus
// the proportional potential; no contact) must not increase with the null-space damping on.
template <class L = Law>
double largest_increase_of_V(double null_damping, double* final_speed = nullptr) {
  Law::Gains g = panda_gains();
  g.null_damping = null_damping;
  g.null_bound = null_damping > 0 ? 2.0 : 0.0;
  const L law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
  Vec7 q0, qd0;
  q0 << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  qd0 << 0.4, -0.3, 0.5, 0.2, -0.6, 0.3, 0.8;  // includes self-motion
  const Vec3 target = panda().position(panda().workspace(q0)) + Vec3(0.03, -0.02, 0.02);
  using Loop = ictl::ClosedLoop<Panda, L, ictl::FreeSpace<double, 3>, ictl::SetPoint<double, 3>>;
  const Loop loop(panda(), law, {}, ictl::SetPoint<double, 3>(target));
  ictl::SimulationSettings set;
  set.duration = 3.0;
  set.step = 2e-4;
  double prev = NAN, rise = 0;
  ictl::simulate(
      loop, loop.initial_state(q0, qd0), set, [&](double t, const typename Loop::State& X) {
        const auto s = loop.signals(t, X);
        const double V =
            0.5 * s.measurement.qd.dot(panda().inertia(panda().workspace(s.measurement.q)) *
                                       s.measurement.qd) +
            law.proportional_potential(s.output.xbar);
        if (!std::isnan(prev)) {
          rise = std::max(rise, V - prev);
        }
        prev = V;
        if (final_speed != nullptr) {
          *final_speed = s.measurement.qd.norm();
        }
      });
  return rise;
}

TEST(RedundantStiffness, TheNullSpaceDampingOnlyRemovesEnergy) {
  // The Panda's plant has no friction here, so without the term nothing damps the self-motion:
  // measured |qd| after 3 s 4.67 rad/s without, 1.3e-4 rad/s with k_N = 10 (M_N = 2 N m); V never
  // rises between samples with it, and rises by 6.7 J with the term's sign flipped.
  double without = 0, with = 0;
  const double rise_off = largest_increase_of_V(0.0, &without);
  const double rise_on = largest_increase_of_V(10.0, &with);
  std::printf(
      "self-motion after 3 s: |qd| = %.3g rad/s without the term, %.3g with; largest rise "
      "of V %.3g / %.3g J\n",
      without, with, rise_off, rise_on);
  EXPECT_LT(rise_on, 1e-8);
  EXPECT_LT(with, 0.1 * without);
  const double rise_flipped = largest_increase_of_V<FlippedNull>(10.0);
  std::printf("with the null-space damping's sign flipped: largest rise of V %.3g J\n",
              rise_flipped);
  EXPECT_GT(rise_flipped, 1e-4);
}

TEST(RedundantStiffness, TheNullSpaceTermIsValidated) {
  Law::Gains g = panda_gains();
  auto build = [&](auto edit) {
    Law::Gains h = g;
    edit(h);
    Law(panda(), h, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
  };
  auto has = [](const std::string& msg, const char* part) {
    return msg.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(ictl_support::rejection([&] { build([](auto& h) { h.null_damping = 5; }); }),
                  "null_bound = 0 must be > 0 when the null-space term is on"));
  EXPECT_TRUE(has(ictl_support::rejection([&] { build([](auto& h) { h.null_bound = 1; }); }),
                  "is set but the null-space term is off"));
  EXPECT_TRUE(has(ictl_support::rejection([&] { build([](auto& h) { h.null_damping = -1; }); }),
                  "null_damping = -1 must be >= 0"));
  // The loop period: 0 is "not given"; NaN, negative, infinite or beyond 1 s is rejected by name.
  for (double T : {double(NAN), -1e-3, double(INFINITY), 2.0}) {
    EXPECT_TRUE(has(ictl_support::rejection([&] { build([T](auto& h) { h.loop_period = T; }); }),
                    "loop_period = "))
        << T;
  }
  EXPECT_EQ(ictl_support::rejection([&] { build([](auto& h) { h.loop_period = 0; }); }),
            "accepted");
  EXPECT_TRUE(has(ictl_support::rejection([&] {
                    build([](auto& h) {
                      h.null_damping = 5;
                      h.null_bound = 11.5;  // 12 N m joints carry up to 0.08 N m of gravity
                    });
                  }),
                  "plus the null-space bound"));
  EXPECT_EQ(ictl_support::rejection([&] {
              build([](auto& h) {
                h.null_damping = 5;
                h.null_bound = 1;
              });
            }),
            "accepted");
}

TEST(RedundantStiffness, AHugeNullDampingKeepsTheTermAtItsBound) {
  // null_damping = 1e200 is valid (its products with valid readings are finite), but |k_N qd|^2
  // overflowed in the norm and the term silently dropped to zero; now a self-motion gets the full
  // M_N of damping torque.
  Law::Gains g;
  g.K_P = Vec3(3000, 3000, 3000);
  g.K_D = Vec3(80, 80, 80);
  g.T = ictl::chains::panda_torque_limits();
  g.null_damping = 1e200;
  g.null_bound = 1;
  const Law law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
  Law::MeasurementType m;
  m.q << 0.1, -M_PI / 4, 0.2, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  const auto w = panda().workspace(m.q);
  const Eigen::Matrix<double, 3, 7> J = panda().jacobian(w);
  m.qd = projected(J, Vec7(0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.5));  // a self-motion
  m.x = panda().position(w);
  Law::Reference ref;
  ref.x = m.x;
  const auto out = law.evaluate(m, ref, {});
  ASSERT_EQ(out.status, ictl::ControlStatus::ok);
  const Vec7 null_torque = out.u - (J.transpose() * out.u_x + panda().gravity(w));
  EXPECT_NEAR(null_torque.norm(), 1.0, 1e-6);
  EXPECT_LT(null_torque.dot(m.qd), 0.0);  // it damps the self-motion
}

TEST(RedundantStiffness, TheRateLimitKeepsTheRateAndTheBound) {
  // A 1 kHz loop on the Panda with the 1000 N m/s limit: the law asks for more at the start (a
  // 5 cm step of the set point); the limited command never moves faster than 1 N m a tick, stays
  // within T_i, and equals the law's once the limit lets go.
  Law::Gains g;
  g.K_P = Vec3(3000, 3000, 3000);
  g.K_D = Vec3(80, 80, 80);
  g.T = ictl::chains::panda_torque_limits();
  g.null_damping = 5;
  g.null_bound = 1;
  const Law law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
  using Limited = ictl::RateLimited<Law>;
  const Limited limited(law, ictl::chains::panda_torque_rate_limits(), 1e-3);
  Vec7 q0;
  q0 << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  const Vec3 target = panda().position(panda().workspace(q0)) + Vec3(0.05, 0.0, -0.03);
  using Loop =
      ictl::ClosedLoop<Panda, Limited, ictl::FreeSpace<double, 3>, ictl::SetPoint<double, 3>>;
  const Loop loop(panda(), limited, {}, ictl::SetPoint<double, 3>(target));
  ictl::SampledSettings set;
  set.period = 1e-3;
  set.substeps = 5;
  set.duration = 2.0;
  set.log_period = 1e-3;
  // Start from gravity compensation, as a robot already holding its pose.
  auto X0 = loop.initial_state(q0, Vec7::Zero());
  X0.tail<7>() = panda().gravity(panda().workspace(q0));
  Vec7 prev = X0.tail<7>();
  double rate = 0, law_rate = 0, margin = INFINITY, gap_end = 0;
  Vec7 prev_law = prev;  // the torque before the loop: the law's first command jumps from it
  ictl::simulate_sampled(loop, X0, set, [&](const auto& k) {
    rate = std::max(rate, (k.output.u - prev).cwiseAbs().maxCoeff() / 1e-3);
    law_rate = std::max(law_rate, (k.output.u_law - prev_law).cwiseAbs().maxCoeff() / 1e-3);
    margin = std::min(margin, (g.T - k.output.u.cwiseAbs()).minCoeff());
    gap_end = (k.output.u - k.output.u_law).norm();
    prev = k.output.u;
    prev_law = k.output.u_law;
  });
  std::printf(
      "rate-limited 1 kHz loop: largest |du/dt| = %.1f N m/s (the law's own %.1f), smallest "
      "margin %.3g N m, final gap to the law %.3g\n",
      rate, law_rate, margin, gap_end);
  EXPECT_LE(rate, 1000 * (1 + 1e-9));
  EXPECT_GT(law_rate, 1000.0);  // the limit was needed
  EXPECT_GT(margin, 0.0);
  EXPECT_LT(gap_end, 1e-9);
}

// The sampled-loop check's numbers hold in a 1 kHz loop: below its smooth limit the self-motion
// decays without reversing, between its smooth and stable limits it reverses every tick and decays,
// and beyond the stable limit it grows until the null-space bound holds it, cycling bang-bang.
TEST(RedundantStiffness, TheSampledLoopCheckPredictsChatterAndInstability) {
  Law::Gains g = panda_gains();
  g.null_damping = 2;
  g.null_bound = 1;
  g.loop_period = 1e-3;
  const auto report = Law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3))).sampled_loop();
  ASSERT_EQ(report.findings.size(), 3U);
  const auto& f = report.findings[1];
  EXPECT_EQ(f.gain, "null_damping");
  EXPECT_EQ(f.joint, 6);  // the wrist's last joint, the lightest
  const double smooth = f.value * f.smooth_scale(), stable = f.value * f.stable_scale();
  std::printf("null_damping at 1 kHz on the Panda: smooth up to %.3f, stable below %.3f\n", smooth,
              stable);
  // The loop at the worst configuration, started with a self-motion on the last joint. A rate
  // limit of 1e9 N m/s never acts (it keeps the loop type of the rate-limit test).
  auto run = [&](double k_N, int* reversals, double* late_speed, double* late_torque) {
    Law::Gains h = g;
    h.null_damping = k_N;
    h.loop_period = 0;  // the unstable one is built too: the check is what is tested
    const Law law(panda(), h, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
    using Limited = ictl::RateLimited<Law>;
    const Limited limited(law, Vec7::Constant(1e9), 1e-3);
    using Loop =
        ictl::ClosedLoop<Panda, Limited, ictl::FreeSpace<double, 3>, ictl::SetPoint<double, 3>>;
    const Loop loop(panda(), limited, {},
                    ictl::SetPoint<double, 3>(panda().position(panda().workspace(f.q))));
    ictl::SampledSettings set;
    set.period = 1e-3;
    set.substeps = 5;
    set.duration = 0.3;
    set.log_period = 1e-3;
    Vec7 qd0 = Vec7::Zero();
    qd0(6) = 0.05;
    auto X0 = loop.initial_state(f.q, qd0);
    X0.tail<7>() = panda().gravity(panda().workspace(f.q));
    double prev = 0;
    *reversals = 0;
    *late_speed = 0;
    *late_torque = 0;
    ictl::simulate_sampled(loop, X0, set, [&](const auto& k) {
      const double v = k.measurement.qd(6);
      if (k.t > 0 && k.t < 0.0055) {  // the first 5 ticks: the fast mode dominates the start
        *reversals += v * prev < 0;
      }
      if (k.t > 0.2) {  // the last 100 ticks
        *late_speed = std::max(*late_speed, std::abs(v));
        *late_torque = std::max(
            *late_torque,
            std::abs(k.output.u(6) - k.output.u_law(6) +
                     (k.output.u_law(6) - panda().gravity(panda().workspace(k.measurement.q))(6))));
      }
      prev = v;
    });
  };
  int r_smooth = 0, r_chatter = 0, r_unstable = 0;
  double v_smooth = 0, v_chatter = 0, v_unstable = 0, u_smooth = 0, u_chatter = 0, u_unstable = 0;
  run(0.9 * smooth, &r_smooth, &v_smooth, &u_smooth);
  run(0.5 * (smooth + stable), &r_chatter, &v_chatter, &u_chatter);
  run(1.2 * stable, &r_unstable, &v_unstable, &u_unstable);
  int r_edge = 0;
  double v_edge = 0, u_edge = 0;
  run(0.9 * stable, &r_edge, &v_edge, &u_edge);  // just inside the stable limit: it decays
  EXPECT_LT(v_edge, 1e-2);
  std::printf(
      "sign reversals of qd_7 in the first 5 ticks %d / %d / %d; in the last 100: max "
      "|qd_7| %.3g / %.3g / %.3g, max |u_7 - g_7| %.3g / %.3g / %.3g\n",
      r_smooth, r_chatter, r_unstable, v_smooth, v_chatter, v_unstable, u_smooth, u_chatter,
      u_unstable);
  EXPECT_EQ(r_smooth, 0);      // no reversal
  EXPECT_EQ(r_chatter, 5);     // a reversal each tick ...
  EXPECT_LT(v_chatter, 1e-3);  // ... decaying from 0.05 rad/s
  EXPECT_EQ(r_unstable, 5);    // a reversal each tick, growing ...
  EXPECT_GT(v_unstable, 0.05);
  EXPECT_GT(u_unstable, 0.5);  // ... until the null-space bound (1 N m) holds it
}

// --- The pose law (controllers/pose_stiffness.hpp) on the Panda -------------------------------

using PoseLaw = ictl::SaturatingPoseStiffnessController<Panda, Sat, SatD>;

Eigen::Matrix3d random_rotation(std::mt19937& gen) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(gen), n(gen), n(gen), n(gen)).normalized().toRotationMatrix();
}

TEST(PoseStiffness, TheBoundHoldsWithTheRotationalPartAtTenToTheFiveStates) {
  // Designs of the position part at the torque envelope of T' = T - (M_R + M_W), random
  // rotational gains and bounds, the null-space term on; states anywhere within the joint limits,
  // errors up to 0.5 m and any orientation, speeds up to 3 rad/s per joint.
  std::mt19937 gen(21);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const Vec7 T = ictl::chains::panda_torque_limits();
  double worst = 0;
  int states = 0;
  for (int d = 0; d < 20; ++d) {
    const double MR = 0.5 + 4 * unit(gen), MW = 0.2 + 2 * unit(gen);
    PoseLaw::Position::Gains g;
    g.K_P = Vec3::Constant(500 + 3000 * unit(gen));
    g.K_D = Vec3::Constant(10 + 200 * unit(gen));
    g.T = T;
    g.form = d % 2 ? ictl::StiffnessForm::spd : ictl::StiffnessForm::sp_sd;
    g.null_damping = 2;
    g.null_bound = 1;
    const auto pose_env = ictl::pose_stiffness_envelope<double, 7, 3>(
        T, panda().gravity_bound(), panda().jacobian_bound(), panda().prismatic_joints(), g.form,
        Vec3::Ones(), Vec3::Constant(0.3), MR + MW, MW / (MR + MW), 0.01, g.null_bound);
    const auto& env = pose_env.position;
    const Vec3 MD = g.form == ictl::StiffnessForm::sp_sd ? env.M_D : Vec3::Constant(3.0);
    PoseLaw::RotationGains r;
    const Eigen::Quaterniond q_d(random_rotation(gen));
    r.K_R = 1 + 200 * unit(gen);
    r.K_W = 0.1 + 20 * unit(gen);
    const PoseLaw law(panda(), g, sp(env.M_P), sd(MD), r, Sat(0.9 * MR, MR), SatD(MW));
    for (int k = 0; k < 5000; ++k, ++states) {
      PoseLaw::MeasurementType m;
      for (int i = 0; i < 7; ++i) {
        const double lo = panda().lower_limits()(i), hi = panda().upper_limits()(i);
        m.q(i) = lo + (hi - lo) * unit(gen);
        m.qd(i) = 3 * sym(gen);
      }
      m.x = panda().position(panda().workspace(m.q));
      PoseLaw::Reference ref;
      ref.x = m.x + 0.5 * Vec3(sym(gen), sym(gen), sym(gen));
      ref.q_d = q_d;
      const auto out = law.evaluate(m, ref, {});
      ASSERT_EQ(out.status, ictl::ControlStatus::ok);
      ASSERT_LE(out.m_R.norm(), MR + MW + 1e-12);
      worst = std::max(worst, out.u.cwiseAbs().cwiseQuotient(T).maxCoeff());
    }
  }
  std::printf("pose law at %d states: largest |u_i| / T_i = %.4f\n", states, worst);
  EXPECT_LT(worst, 1.0);  // strictly: the final clip to T_i never acted
}

// The pose envelope: M_R + M_W as given and split, the position part's envelope against T - b on
// the revolute joints only, its margins those of the whole command; a b beyond a joint's headroom
// is rejected naming the joint.
TEST(PoseStiffness, TheEnvelopeBudgetsTheRotationOnTheRevoluteJoints) {
  const Vec7 T = ictl::chains::panda_torque_limits();
  const auto& Bg = panda().gravity_bound();
  const auto& BJ = panda().jacobian_bound();
  const Vec3 w = Vec3::Ones(), rho = Vec3::Constant(0.3);
  const auto e = ictl::pose_stiffness_envelope<double, 7, 3>(
      T, Bg, BJ, panda().prismatic_joints(), ictl::StiffnessForm::sp_sd, w, rho, 2.0, 0.25);
  EXPECT_DOUBLE_EQ(e.M_R, 1.5);
  EXPECT_DOUBLE_EQ(e.M_W, 0.5);
  EXPECT_TRUE(e.position.design.sufficient());
  const auto direct = ictl::stiffness_envelope<double, 7, 3>(T - Vec7::Constant(2.0), Bg, BJ,
                                                             ictl::StiffnessForm::sp_sd, w, rho);
  EXPECT_EQ(e.position.M_P, direct.M_P);
  const auto none =
      ictl::stiffness_envelope<double, 7, 3>(T, Bg, BJ, ictl::StiffnessForm::sp_sd, w, rho);
  EXPECT_LT(e.position.M_P(0), none.M_P(0));  // the rotation's share comes out of the position's
  // |u_i| <= B_gi + B_Ji demand + b: the margin against T is the position part's against T'.
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(e.position.margin(i), T(i) - Bg(i) - BJ(i) * e.position.design.demand - 2.0, 1e-9);
  }
  EXPECT_NEAR(e.largest_rotation_bound, (T - Bg).minCoeff(), 1e-12);
  std::printf("Panda pose envelope: %s\n", e.report().c_str());
  // A prismatic joint keeps its T_i (its row of J_w is zero).
  const Eigen::Vector3d T3(50, 40, 30), Bg3(1, 2, 3), BJ3(1, 1, 1);
  const auto p = ictl::pose_stiffness_envelope<double, 3, 3>(
      T3, Bg3, BJ3, {false, true, false}, ictl::StiffnessForm::sp_sd, w, rho, 5.0, 0.3);
  EXPECT_EQ(p.T_position, Eigen::Vector3d(45, 40, 25));
  auto reject = [&](double b, double split) {
    return ictl_support::rejection([&] {
      (void)ictl::pose_stiffness_envelope<double, 7, 3>(
          T, Bg, BJ, panda().prismatic_joints(), ictl::StiffnessForm::sp_sd, w, rho, b, split);
    });
  };
  EXPECT_NE(reject(11.99, 0.3).find("leaves joint 5 no headroom"), std::string::npos);
  EXPECT_NE(reject(-1, 0.3).find("rotation_bound"), std::string::npos);
  EXPECT_NE(reject(INFINITY, 0.3).find("rotation_bound"), std::string::npos);
  EXPECT_NE(reject(NAN, 0.3).find("rotation_bound"), std::string::npos);
  EXPECT_NE(reject(1e300, 0.3).find("no headroom"), std::string::npos);
  EXPECT_NE(reject(2, NAN).find("rotation_split"), std::string::npos);
  EXPECT_NE(reject(2, -0.1).find("rotation_split"), std::string::npos);
  EXPECT_NE(reject(2, 1.0).find("rotation_split"), std::string::npos);
  EXPECT_EQ(reject(2, 0.0), "accepted");
}

TEST(PoseStiffness, WithoutTheRotationalGainsItIsThePositionLaw) {
  Law::Gains g;
  g.K_P = Vec3(1000, 1500, 2000);
  g.K_D = Vec3(60, 70, 80);
  g.T = ictl::chains::panda_torque_limits();
  g.null_damping = 2;
  g.null_bound = 1;
  const Law position(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)));
  PoseLaw::RotationGains r;
  r.K_R = 0;
  r.K_W = 0;
  const PoseLaw pose(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), r, Sat(1.8, 2.0), SatD(1.0));
  std::mt19937 gen(22);
  std::uniform_real_distribution<double> sym(-1, 1);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    PoseLaw::MeasurementType m;
    for (int i = 0; i < 7; ++i) {
      m.q(i) = 1.5 * sym(gen);
      m.qd(i) = 2 * sym(gen);
    }
    m.x = panda().position(panda().workspace(m.q));
    PoseLaw::Reference ref;
    ref.x = m.x + 0.2 * Vec3(sym(gen), sym(gen), sym(gen));
    ref.q_d = Eigen::Quaterniond(random_rotation(gen));
    worst =
        std::max(worst, (pose.compute(m, ref) - position.compute(m, ref)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

// From a large error (0.29 m and 120 degrees) in free space, on the Panda (n = 7) and the PUMA 560
// (n = 6, the square case m = n of the pose): V of (29) plus U_R never increases between samples
// over 10 s of RK4, and the arm reaches x_d and R_d; with the rotational damping's sign flipped (a
// mutant of the law) V rises.
constexpr double kPoseKW = 2.0, kPoseMW = 1.0;

using Puma = ictl::ChainModel<double, 6>;
const Puma& puma() {
  static const Puma p(ictl_support::puma_without_viscous_friction());
  return p;
}
template <class Arm>
using PoseLawOn = ictl::SaturatingPoseStiffnessController<Arm, Sat, SatD>;

template <class Arm>
struct FlippedDamping : PoseLawOn<Arm> {
  using Base = PoseLawOn<Arm>;
  using Base::Base;
  // The law with +sigma_W(k_W |w|) w/|w| in place of -: twice the damping part added back.
  typename Base::Output evaluate(const typename Base::MeasurementType& m,
                                 const typename Base::Reference& ref,
                                 const typename Base::State& s) const noexcept {
    typename Base::Output out = Base::evaluate(m, ref, s);
    const auto ws = this->model().workspace(m.q);
    const auto Jw = this->model().angular_jacobian(ws);
    const Vec3 w = Jw * m.qd;
    if (w.norm() > 0) {
      out.u += 2 * Jw.transpose() * (SatD(kPoseMW)(kPoseKW * w.norm()) / w.norm() * w);
    }
    return out;
  }
};

struct PoseRun {
  double rise = 0, V0 = 0, angle_end = 0, error_end = 0;
};

// The position bounds M_P, M_D and the rotational M_R: the Panda's carry the light arm at a few N;
// the PUMA's links weigh up to 17 kg and take 20 N and 6 N m to reach the pose within the run.
template <class L, class Arm>
PoseRun pose_run(const Arm& arm, const typename Arm::JointVector& q0, const Vec3& offset,
                 const typename Arm::JointVector& T, double MP, double MR,
                 ictl::RotationTask task) {
  using JV = typename Arm::JointVector;
  typename L::Position::Gains g;
  g.K_P = Vec3(800, 800, 800);
  g.K_D = Vec3(60, 60, 60);
  g.T = T;
  g.null_damping = 5;
  g.null_bound = 1;
  const auto w0 = arm.workspace(q0);
  typename L::RotationGains r;
  const Eigen::Quaterniond q_d(
      Eigen::AngleAxisd(2 * M_PI / 3, Vec3(1, 1, 0).normalized()).toRotationMatrix() *
      arm.orientation(w0));
  r.K_R = 20;
  r.K_W = kPoseKW;
  r.task = task;
  const L law(arm, g, sp(Vec3::Constant(MP)), sd(Vec3::Constant(MP / 2)), r, Sat(0.9 * MR, MR),
              SatD(kPoseMW));
  const Vec3 target = arm.position(w0) + offset;
  using Target = ictl::HeldOrientation<double, ictl::SetPoint<double, 3>>;
  using Loop = ictl::ClosedLoop<Arm, L, ictl::FreeSpace<double, 3>, Target>;
  const Loop loop(arm, law, {}, Target(ictl::SetPoint<double, 3>(target), q_d));
  ictl::SimulationSettings set;
  set.duration = ictl_support::run_length(10.0);
  set.step = 2e-4;
  PoseRun res;
  double prev = NAN;
  const ictl::FreeSpace<double, 3> free;
  ictl::simulate(loop, loop.initial_state(q0, JV::Zero()), set,
                 [&](double t, const typename Loop::State& X) {
                   const auto sig = loop.signals(t, X);
                   const double V = law.lyapunov(sig.measurement, sig.reference, sig.output, free);
                   if (std::isnan(prev)) {
                     res.V0 = V;
                   } else {
                     res.rise = std::max(res.rise, V - prev);
                   }
                   prev = V;
                   res.angle_end = sig.output.e_R.norm();
                   res.error_end = sig.output.xbar.norm();
                 });
  return res;
}

template <class Arm>
void expect_the_pose_law_keeps_v(const char* name, const Arm& arm,
                                 const typename Arm::JointVector& q0, const Vec3& offset,
                                 const typename Arm::JointVector& T, double MP, double MR,
                                 ictl::RotationTask task = ictl::RotationTask::full) {
  const PoseRun run = pose_run<PoseLawOn<Arm>>(arm, q0, offset, T, MP, MR, task);
  std::printf(
      "%s, pose law from %.2g m and 120 degrees: V0 = %.4g J, largest rise of V %.3g J; at %.3g s "
      "|e| = %.3g rad, |x - x_d| = %.3g m\n",
      name, offset.norm(), run.V0, run.rise, ictl_support::run_length(10.0), run.angle_end,
      run.error_end);
  constexpr double tolerance = 1e-7;  // of V0: RK4's error at 0.2 ms (measured below 1e-11)
  EXPECT_LT(run.rise, tolerance * run.V0);
  if (!ictl_support::kShortRuns) {  // the pose reached: the whole run only
    EXPECT_LT(run.angle_end, 1e-3);
    EXPECT_LT(run.error_end, 1e-3);
  }
  const PoseRun flipped = pose_run<FlippedDamping<Arm>>(arm, q0, offset, T, MP, MR, task);
  std::printf("%s, with the rotational damping's sign flipped: largest rise of V %.3g J\n", name,
              flipped.rise);
  // The mutant clears the law's tolerance a hundredfold (measured: 6.1e-3 J Panda, 2.1e-3 J PUMA).
  EXPECT_GT(flipped.rise, 100 * tolerance * run.V0);
}

TEST(PoseStiffness, VNeverIncreasesFromLargeErrorsAndTheArmReachesThePose) {
  Vec7 q0;
  q0 << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  expect_the_pose_law_keeps_v("Panda", panda(), q0, Vec3(0.2, -0.15, 0.15),
                              ictl::chains::panda_torque_limits(), 4.0, 3.0);
}

// The 5-row task: only the tool's z axis held (q_d is the start turned 120 degrees about (1, 1, 0):
// the axis is 119.5 degrees off), the roll left to the null-space term.
TEST(PoseStiffness, VNeverIncreasesWithTheTiltTask) {
  Vec7 q0;
  q0 << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  expect_the_pose_law_keeps_v("Panda, tilt task", panda(), q0, Vec3(0.2, -0.15, 0.15),
                              ictl::chains::panda_torque_limits(), 4.0, 3.0,
                              ictl::RotationTask::tilt);
}

// The equilibrium in contact with a moment, the generalisation of (26): on the 6-joint PUMA, with
// x_d and R_d placed so that s_P(K_P xbar) = -f_e and e = e*(m_e), the law's command at rest is
// exactly g + J_v^T f_e + J_w^T m_e, the torque that holds the arm against the contact.
TEST(PoseStiffness, AtRestTheRotationalMomentBalancesTheContactMoment) {
  Puma::JointVector q, T;
  q << 0, -1.0, 0.5, 0, 1.0, 0;
  T << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;
  PoseLawOn<Puma>::Position::Gains g;
  g.K_P = Vec3(800, 900, 1000);
  g.K_D = Vec3(60, 60, 60);
  g.T = T;
  PoseLawOn<Puma>::RotationGains r;
  r.K_R = 40;
  r.K_W = 2;
  const Vec3 MP(20, 20, 20);
  const PoseLawOn<Puma> law(puma(), g, sp(MP), sd(Vec3(10, 10, 10)), r, Sat(2.7, 3.0), SatD(1.0));
  const auto ws = puma().workspace(q);
  const Vec3 f_e(3, -2, -12);  // what the tool exerts on the environment
  for (const Vec3& m_e : {Vec3(0.5, -0.3, 0.2), Vec3(0, 0, 2.9), Vec3(1.2, 2.0, -1.0)}) {
    const Vec3 e = law.rotational_equilibrium(m_e);
    ASSERT_TRUE(e.allFinite());
    PoseLawOn<Puma>::MeasurementType m;
    m.q = q;
    m.qd.setZero();
    m.x = puma().position(ws);
    m.fe = f_e;
    m.me = m_e;
    PoseLawOn<Puma>::Reference ref;
    Vec3 xbar;
    for (int j = 0; j < 3; ++j) {
      xbar(j) = Sat(0.9 * MP(j), MP(j)).inverse(-f_e(j)) / g.K_P(j);
    }
    ref.x = m.x - xbar;
    ref.q_d = Eigen::Quaterniond(ictl::rotation_of<double>(e) * puma().orientation(ws));
    const auto out = law.evaluate(m, ref, {});
    const Puma::JointVector hold = puma().gravity(ws) + puma().jacobian(ws).transpose() * f_e +
                                   puma().angular_jacobian(ws).transpose() * m_e;
    EXPECT_LT((out.u - hold).cwiseAbs().maxCoeff(), 1e-9) << m_e.transpose();
    EXPECT_LT((out.m_R - m_e).norm(), 1e-9);
  }
  // Beyond the stiffness's bound M_R = 3 N m no orientation balances the moment.
  EXPECT_FALSE(law.rotational_equilibrium(Vec3(0, 3.0, 0)).allFinite());
  EXPECT_EQ(law.rotational_equilibrium(Vec3::Zero()), Vec3::Zero());
}

// The tilt task ignores the roll of q_d about the tool axis; its e is the shortest rotation of
// the axis, perpendicular to it; with the axis aligned it only damps the tilting velocity.
TEST(PoseStiffness, TheTiltTaskIgnoresTheRollAboutTheToolAxis) {
  Law::Gains g = panda_gains();
  PoseLaw::RotationGains r;
  r.K_R = 30;
  r.K_W = 3;
  r.task = ictl::RotationTask::tilt;
  r.axis = Vec3(0, 0, 2);  // normalised by the law
  const PoseLaw law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), r, Sat(1.8, 2.0), SatD(1.0));
  std::mt19937 gen(23);
  std::uniform_real_distribution<double> sym(-1, 1);
  double worst = 0, along = 0;
  for (int k = 0; k < 1000; ++k) {
    PoseLaw::MeasurementType m;
    for (int i = 0; i < 7; ++i) {
      m.q(i) = 1.5 * sym(gen);
      m.qd(i) = 2 * sym(gen);
    }
    const auto ws = panda().workspace(m.q);
    m.x = panda().position(ws);
    PoseLaw::Reference ref;
    ref.x = m.x + 0.1 * Vec3(sym(gen), sym(gen), sym(gen));
    ref.q_d = Eigen::Quaterniond(random_rotation(gen));
    PoseLaw::Reference rolled = ref;  // q_d turned about its own tool axis
    rolled.q_d = ref.q_d * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI * sym(gen), Vec3::UnitZ()));
    const auto out = law.evaluate(m, ref, {});
    worst = std::max(worst, (out.u - law.evaluate(m, rolled, {}).u).cwiseAbs().maxCoeff());
    const Vec3 a = panda().orientation(ws).col(2);
    along = std::max(along, std::abs(out.e_R.dot(a)));
    const Vec3 a_d = ref.q_d.toRotationMatrix().col(2);
    ASSERT_NEAR(out.e_R.norm(), std::acos(std::clamp(a.dot(a_d), -1.0, 1.0)), 1e-9);
  }
  EXPECT_LT(worst, 1e-9);  // the rotation matrices' rounding, through atan2
  EXPECT_LT(along, 1e-12);
  // The full task on the same states does see the roll: the test can tell the two apart.
  PoseLaw::RotationGains full = r;
  full.task = ictl::RotationTask::full;
  const PoseLaw law6(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), full, Sat(1.8, 2.0),
                     SatD(1.0));
  PoseLaw::MeasurementType m;
  m.q << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  const auto ws = panda().workspace(m.q);
  m.x = panda().position(ws);
  PoseLaw::Reference ref;
  ref.x = m.x;
  ref.q_d = Eigen::Quaterniond(panda().orientation(ws)) *
            Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));  // a pure roll
  EXPECT_LT(law.evaluate(m, ref, {}).e_R.norm(), 1e-12);                // no tilt: no error
  EXPECT_NEAR(law6.evaluate(m, ref, {}).e_R.norm(), 0.5, 1e-12);
  for (const Vec3& bad : {Vec3::Zero().eval(), Vec3(NAN, 0, 1), Vec3(INFINITY, 0, 0)}) {
    r.axis = bad;
    EXPECT_NE(ictl_support::rejection([&] {
                PoseLaw law_bad(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), r, Sat(1.8, 2.0),
                                SatD(1.0));
              }).find("axis"),
              std::string::npos)
        << bad.transpose();
  }
}

TEST(PoseStiffness, VNeverIncreasesOnTheSixJointPuma) {
  Puma::JointVector q0, T;
  q0 << 0.2, -0.5, 0.4, 0.3, 0.9, 0.2;
  T << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;  // examples/urdf_arm.cpp's limits
  expect_the_pose_law_keeps_v("PUMA 560", puma(), q0, Vec3(0.2, -0.15, 0.15), T, 20.0, 6.0);
}

TEST(PoseStiffness, TheRotationalPartIsValidated) {
  Law::Gains g = panda_gains();
  auto make = [&](const PoseLaw::RotationGains& r, double MR) {
    return ictl_support::rejection([&] {
      PoseLaw law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), r, Sat(0.9 * MR, MR),
                  SatD(1.0));
    });
  };
  PoseLaw::RotationGains r;
  r.K_W = 1;
  EXPECT_NE(make(r, 2.0).find("K_R was not set"), std::string::npos);
  r.K_R = -1;
  EXPECT_NE(make(r, 2.0).find("K_R"), std::string::npos);
  r.K_R = 10;
  r.K_W = NAN;
  EXPECT_NE(make(r, 2.0).find("K_W"), std::string::npos);
  r.K_W = INFINITY;
  EXPECT_NE(make(r, 2.0).find("K_W"), std::string::npos);
  r.K_W = 1e308;  // finite, but K_W |w| overflows at the largest valid reading
  EXPECT_NE(make(r, 2.0).find("overflow"), std::string::npos);
  r.K_W = 1;
  EXPECT_NE(make(r, 12.0).find("must exceed the rotational bound"), std::string::npos);  // T_7 = 12
  EXPECT_EQ(make(r, 2.0), "accepted");
}

// The sampled-loop check covers the rotational damping: k_W's rate is T lambda_max(M^-1 k_W J_w^T
// J_w) at its worst configuration, and a k_W above its largest stable value is rejected by name.
TEST(PoseStiffness, TheSampledLoopChecksTheRotationalDamping) {
  Law::Gains g = panda_gains();
  g.loop_period = 1e-3;
  PoseLaw::RotationGains r;
  r.K_R = 30;
  r.K_W = 2;
  auto make = [&](const PoseLaw::RotationGains& rg) {
    return PoseLaw(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), rg, Sat(1.8, 2.0), SatD(1.0));
  };
  const auto report = make(r).sampled_loop();
  std::printf("%s\n", report.report().c_str());
  const auto* kw = &report.findings.front();
  for (const auto& f : report.findings) {
    if (f.gain == "K_W") {
      kw = &f;
    }
  }
  ASSERT_EQ(kw->gain, "K_W");
  EXPECT_EQ(kw->value, 2.0);
  const auto ws = panda().workspace(kw->q);
  const Eigen::Matrix<double, 3, 7> Jw = panda().angular_jacobian(ws);
  const Eigen::Matrix<double, 7, 7> D = r.K_W * Jw.transpose() * Jw;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig(
      D, panda().inertia(ws));
  EXPECT_NEAR(kw->rate, 1e-3 * eig.eigenvalues().maxCoeff(), 1e-6 * kw->rate);
  EXPECT_EQ(report.findings.back().gain, "every damping together");
  // Just above the largest stable k_W (2 / (T lambda) times it) the law is refused, just below not.
  PoseLaw::RotationGains high = r, low = r;
  high.K_W = 1.01 * kw->value * kw->stable_scale();
  low.K_W = 0.99 * kw->value * kw->stable_scale();
  const std::string refused = ictl_support::rejection([&] { (void)make(high); });
  EXPECT_NE(refused.find("K_W"), std::string::npos) << refused;
  EXPECT_NE(refused.find("unstable"), std::string::npos) << refused;
  // (below it, k_W alone is stable; together with K_D the loop may still fail: not asked here)
  const auto lower = ictl_support::rejection([&] { (void)make(low); });
  EXPECT_EQ(lower.find("K_W: T lambda"), std::string::npos) << lower;
}

// A q_d that is not a unit quaternion (to 10 %) gives the safe command: gravity within the limits.
TEST(PoseStiffness, ACorruptedOrientationReferenceGivesTheSafeCommand) {
  Law::Gains g = panda_gains();
  PoseLaw::RotationGains r;
  r.K_R = 10;
  r.K_W = 1;
  const PoseLaw law(panda(), g, sp(Vec3(8, 8, 8)), sd(Vec3(3, 3, 3)), r, Sat(1.8, 2.0), SatD(1.0));
  PoseLaw::MeasurementType m;
  m.q << 0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.6;
  m.qd.setConstant(0.2);
  const auto ws = panda().workspace(m.q);
  m.x = panda().position(ws);
  PoseLaw::Reference ref;
  ref.x = m.x + Vec3(0.01, 0, 0);
  ref.q_d = Eigen::Quaterniond(panda().orientation(ws));
  ASSERT_EQ(law.evaluate(m, ref, {}).status, ictl::ControlStatus::ok);
  const Vec7 T = ictl::chains::panda_torque_limits();
  for (const double scale : {0.0, 2.0, double(NAN)}) {
    PoseLaw::Reference bad = ref;
    bad.q_d.coeffs() *= scale;
    const auto out = law.evaluate(m, bad, {});
    EXPECT_EQ(out.status, ictl::ControlStatus::invalid_measurement) << scale;
    EXPECT_TRUE(out.u.allFinite()) << scale;
    EXPECT_TRUE((out.u.cwiseAbs().array() <= T.array()).all()) << scale;
    EXPECT_LT((out.u - panda().gravity(ws)).norm(), 1e-9) << scale;  // gravity is within T here
  }
}

TEST(PandaFriction, ReproducesThePublishedValues) {
  // Gaz et al. 2019 Table I, checked against ../shared/ARM7.md section 4 (copied here): tau_f at
  // qd = +0.5 rad/s, and zero at rest.
  const auto f = ictl::chains::panda_friction();
  Vec7 expected;
  expected << 0.213, 0.378, 0.387, 0.514, 0.364, 0.178, 0.274;
  EXPECT_LT((f.smooth_torque(Vec7::Constant(0.5)) - expected).cwiseAbs().maxCoeff(), 0.6e-3);
  EXPECT_LT(f.smooth_torque(Vec7::Zero()).cwiseAbs().maxCoeff(), 1e-15);
  Vec7 plus, minus;
  plus << 0.2455, 0.3852, 0.3938, 0.5752, 0.3738, 0.1785, 0.2773;
  minus << -0.3006, -0.4871, -0.2469, -0.7042, -0.4653, -0.1245, -0.2876;
  EXPECT_LT((f.smooth_torque(Vec7::Constant(50.0)) - plus).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((f.smooth_torque(Vec7::Constant(-50.0)) - minus).cwiseAbs().maxCoeff(), 1e-4);
  // As the plant's friction, it slows a free joint: the forward dynamics subtract it.
  const Panda p = panda().with_friction(f);
  Vec7 q, qd;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  qd.setConstant(0.5);
  const auto w = p.workspace(q);
  const Vec7 tau = p.gravity(w) + p.coriolis(w, qd);
  const Vec7 qdd = ictl::forward_dynamics(p, w, qd, tau, Vec3::Zero());
  EXPECT_LT((p.inertia(w) * qdd + expected).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
