// Plant forward dynamics with stick-slip friction.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ictl/models/two_link_arm.hpp"
#include "ictl/sim/forward_dynamics.hpp"

namespace {

using Arm = ictl::TwoLinkArm<double>;
using Vec2 = Arm::JointVector;

TEST(ForwardDynamics, InvertsTheInverseDynamicsWithoutCoulombFriction) {
  const Arm::Friction viscous(Vec2(2.288, 0.175), Vec2::Zero(), Vec2::Zero());
  const Arm arm(Arm::table1_kinematics(), Arm::table1_dynamics(), viscous);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 1000; ++k) {
    const Vec2 q(u(gen), u(gen)), qd(u(gen), u(gen)), qdd(10 * u(gen), 10 * u(gen)),
        fe(u(gen), u(gen));
    const auto t = Arm::workspace(q);
    const Vec2 tau = arm.inertia(t) * qdd + arm.coriolis(t, qd) + arm.gravity(t) +
                     viscous.viscous().cwiseProduct(qd) + arm.jacobian(t).transpose() * fe;
    EXPECT_LT((ictl::forward_dynamics(arm, t, qd, tau, fe) - qdd).norm(), 1e-9 * (1 + qdd.norm()));
  }
}

TEST(ForwardDynamics, SlidingJointsSeeTheirCoulombLevelInEachDirection) {
  const Arm arm;  // Section 5 friction: 7.17 N m for qd1 > 0, 8.049 N m for qd1 < 0
  const auto t = Arm::workspace(Vec2(0.3, 1.0));
  for (double s : {+1.0, -1.0}) {
    const Vec2 qd(s * 0.5, s * 0.5);
    const Vec2 tau = arm.coriolis(t, qd) + arm.gravity(t);  // no net drive besides friction
    const Vec2 qdd = ictl::forward_dynamics(arm, t, qd, tau, Vec2::Zero());
    const Vec2 f = -arm.inertia(t) * qdd;  // friction torque that produced the acceleration
    const Vec2 expected =
        arm.friction().viscous().cwiseProduct(qd) + Vec2(s > 0 ? 7.17 : -8.049, s * 1.734);
    EXPECT_LT((f - expected).norm(), 1e-9);
  }
}

TEST(ForwardDynamics, AJointAtRestSticksBelowItsCoulombLevelAndSlipsAbove) {
  const Arm arm;
  const auto t = Arm::workspace(Vec2(0.3, 1.0));
  const Vec2 hold = arm.gravity(t);
  // Extra torque on joint 1 within +-7.17 (positive) / 8.049 (negative): both joints stay.
  for (double extra : {5.0, 7.0, -8.0}) {
    const Vec2 qdd =
        ictl::forward_dynamics(arm, t, Vec2::Zero(), hold + Vec2(extra, 0), Vec2::Zero());
    EXPECT_LT(qdd.norm(), 1e-12) << "extra = " << extra;
  }
  // Beyond the level joint 1 slips with the net torque extra - level.
  const Vec2 qdd = ictl::forward_dynamics(arm, t, Vec2::Zero(), hold + Vec2(9.0, 0), Vec2::Zero());
  EXPECT_GT(qdd(0), 0.0);
  // Residual speed inside the stick band decays instead of creeping.
  const Vec2 creep(5e-4, -5e-4);
  const Vec2 qdd2 =
      ictl::forward_dynamics(arm, t, creep, hold + arm.coriolis(t, creep), Vec2::Zero());
  EXPECT_LT(qdd2(0), 0.0);
  EXPECT_GT(qdd2(1), 0.0);
}

}  // namespace
