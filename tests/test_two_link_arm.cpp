// The 2-DOF arm of [AI]: regressor identities (Properties 1, 3, 4), Jacobian and Jdot*qdot against
// finite differences of the forward kinematics, inverse kinematics, parameter checks.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <stdexcept>

#include "ictl/models/two_link_arm.hpp"

namespace {

using Arm = ictl::TwoLinkArm<double>;
using Vec2 = Arm::JointVector;

class Random {
 public:
  explicit Random(unsigned seed) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  Vec2 vec2(double lo, double hi) { return Vec2(uniform(lo, hi), uniform(lo, hi)); }
  Arm::DynParams dyn() {
    Arm::DynParams d;
    for (int i = 0; i < 5; ++i) {
      d(i) = uniform(-5, 5);
    }
    return d;
  }

 private:
  std::mt19937 gen_;
};

constexpr int kSamples = 2000;

TEST(TwoLinkArm, DynamicRegressorReproducesInverseDynamics) {
  Random rnd(1);
  for (int k = 0; k < kSamples; ++k) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI), qd = rnd.vec2(-5, 5), qdd = rnd.vec2(-50, 50);
    const Arm::DynParams theta = rnd.dyn();  // linear in theta: any values, not only physical ones
    const auto t = Arm::workspace(q);
    const Vec2 lhs =
        Arm::inertia(t, theta) * qdd + Arm::coriolis(t, qd, theta) + Arm::gravity(t, theta);
    const Vec2 rhs = Arm::dynamic_regressor(t, qd, qdd) * theta;
    EXPECT_LT((lhs - rhs).norm(), 1e-12 * (1 + lhs.norm())) << "q = " << q.transpose();
  }
}

TEST(TwoLinkArm, KinematicRegressorReproducesTaskVelocity) {
  Random rnd(2);
  for (int k = 0; k < kSamples; ++k) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI), qd = rnd.vec2(-5, 5);
    const Arm::KinParams theta(rnd.uniform(0.1, 1), rnd.uniform(0.1, 1));
    const auto t = Arm::workspace(q);
    const Vec2 lhs = Arm::jacobian(t, theta) * qd;
    EXPECT_LT((lhs - Arm::kinematic_regressor(t, qd) * theta).norm(), 1e-14 * (1 + lhs.norm()));
  }
}

TEST(TwoLinkArm, ContactRegressorReproducesContactTorque) {
  Random rnd(3);
  for (int k = 0; k < kSamples; ++k) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI), fe = rnd.vec2(-100, 100);
    const Arm::KinParams theta(rnd.uniform(0.1, 1), rnd.uniform(0.1, 1));
    const auto t = Arm::workspace(q);
    const Vec2 lhs = Arm::jacobian(t, theta).transpose() * fe;
    EXPECT_LT((lhs - Arm::contact_regressor(t, fe) * theta).norm(), 1e-13 * (1 + lhs.norm()));
  }
}

TEST(TwoLinkArm, JacobianMatchesFiniteDifferenceOfKinematics) {
  Random rnd(4);
  const Arm::KinParams k = Arm::table1_kinematics();
  constexpr double h = 1e-6;
  for (int s = 0; s < kSamples; ++s) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI);
    const Arm::Jacobian J = Arm::jacobian(Arm::workspace(q), k);
    for (int j = 0; j < 2; ++j) {
      const Vec2 dq = h * Vec2::Unit(j);
      const Vec2 fd =
          (Arm::position(Arm::workspace(q + dq), k) - Arm::position(Arm::workspace(q - dq), k)) /
          (2 * h);
      EXPECT_LT((J.col(j) - fd).norm(), 1e-8) << "column " << j << " at q = " << q.transpose();
    }
  }
}

TEST(TwoLinkArm, JacobianDotQdotMatchesFiniteDifferenceAlongMotion) {
  Random rnd(5);
  const Arm::KinParams k = Arm::table1_kinematics();
  constexpr double h = 1e-6;
  for (int s = 0; s < kSamples; ++s) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI), qd = rnd.vec2(-5, 5);
    // d/dt (J(q(t)) qd) at fixed qd, along q(t) = q + t qd.
    const Vec2 fd = (Arm::jacobian(Arm::workspace(q + h * qd), k) * qd -
                     Arm::jacobian(Arm::workspace(q - h * qd), k) * qd) /
                    (2 * h);
    EXPECT_LT((Arm::jacobian_dot_qdot(Arm::workspace(q), qd, k) - fd).norm(),
              1e-6 * (1 + fd.norm()));
  }
}

TEST(TwoLinkArm, CoriolisProductIsTheVelocityTermOfLagrangeEquations) {
  // C qd = Mdot qd - 1/2 d/dq (qd^T M qd): checked by finite differences of M.
  Random rnd(6);
  const Arm::DynParams d = Arm::table1_dynamics();
  constexpr double h = 1e-6;
  for (int s = 0; s < kSamples; ++s) {
    const Vec2 q = rnd.vec2(-M_PI, M_PI), qd = rnd.vec2(-5, 5);
    const Arm::JointMatrix Mdot = (Arm::inertia(Arm::workspace(q + h * qd), d) -
                                   Arm::inertia(Arm::workspace(q - h * qd), d)) /
                                  (2 * h);
    Vec2 grad;
    for (int j = 0; j < 2; ++j) {
      const Vec2 dq = h * Vec2::Unit(j);
      grad(j) = (qd.dot(Arm::inertia(Arm::workspace(q + dq), d) * qd) -
                 qd.dot(Arm::inertia(Arm::workspace(q - dq), d) * qd)) /
                (2 * h);
    }
    const Vec2 expected = Mdot * qd - 0.5 * grad;
    EXPECT_LT((Arm::coriolis(Arm::workspace(q), qd, d) - expected).norm(),
              1e-6 * (1 + expected.norm()));
  }
}

TEST(TwoLinkArm, InverseKinematicsInvertsForwardKinematicsOnBothBranches) {
  Random rnd(7);
  const Arm::KinParams k(0.45, 0.30);
  for (int s = 0; s < kSamples; ++s) {
    Vec2 q = rnd.vec2(-M_PI, M_PI);
    q(1) =
        std::copysign(rnd.uniform(0.05, M_PI - 0.05), q(1));  // away from the folded/stretched arm
    const Vec2 x = Arm::position(Arm::workspace(q), k);
    const auto sol =
        Arm::inverse_kinematics(x, k, q(1) > 0 ? ictl::Elbow::positive : ictl::Elbow::negative);
    ASSERT_TRUE(sol.has_value());
    EXPECT_LT((Arm::position(Arm::workspace(*sol), k) - x).norm(), 1e-12);
    // Same joint angles up to a full turn.
    EXPECT_NEAR(std::remainder((*sol)(0) - q(0), 2 * M_PI), 0.0, 1e-9);
    EXPECT_NEAR((*sol)(1), q(1), 1e-9);
  }
  EXPECT_FALSE(Arm::inverse_kinematics(Vec2(0.8, 0.0), k, ictl::Elbow::positive).has_value());
  EXPECT_FALSE(Arm::inverse_kinematics(Vec2(0.1, 0.0), k, ictl::Elbow::positive).has_value());
}

TEST(TwoLinkArm, PaperInitialPointsGiveDocumentedJointAngles) {
  // [AI] Test 1 starts at x(0) = (0.45, -0.45): on the positive elbow branch q(0) = (0, pi/2).
  const auto q =
      Arm::inverse_kinematics(Vec2(0.45, -0.45), Arm::table1_kinematics(), ictl::Elbow::positive);
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR((*q)(0), 0.0, 1e-12);
  EXPECT_NEAR((*q)(1), M_PI / 2, 1e-12);
}

TEST(TwoLinkArm, BodyDataReproduceTable1) {
  // ../docs/reproduction.md: the physical link data give Table 1 to its rounding.
  const Arm::DynParams d =
      Arm::dynamics_from_bodies(23.902, 3.880, 0.45, 0.091, 0.048, 1.266, 0.093, 9.81);
  const Arm::DynParams table = Arm::table1_dynamics();
  const Arm::DynParams tol = (Arm::DynParams() << 1e-3, 1e-3, 1e-3, 2e-3, 3e-3).finished();
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(d(i), table(i), tol(i)) << "theta_d" << i + 1;
  }
}

TEST(TwoLinkArm, InertiaIsPositiveDefiniteForTable1AndRejectedOtherwise) {
  Random rnd(8);
  for (int s = 0; s < 200; ++s) {
    const auto t = Arm::workspace(rnd.vec2(-M_PI, M_PI));
    EXPECT_GT(Arm::inertia(t, Arm::table1_dynamics()).determinant(), 0);
  }
  Arm::DynParams bad = Arm::table1_dynamics();
  bad(1) = 1.0;  // theta_d3 (theta_d1 - theta_d3) - theta_d2^2 < 0
  try {
    Arm arm(Arm::table1_kinematics(), bad, Arm::Friction());
    FAIL() << "accepted a non positive definite inertia";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Arm(Arm::KinParams(0.45, -0.1), Arm::table1_dynamics(), Arm::Friction()),
               std::invalid_argument);
}

}  // namespace
