// The closed-form dynamics agree with Orocos KDL (ChainDynParam and recursive Newton-Euler) for the
// 2-DOF arm (from its link data) and the reconstructed ROTRADI. Built only when KDL is found.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ictl/models/rotradi.hpp"
#include "ictl/models/two_link_arm.hpp"
#include "peers/kdl_models.hpp"

namespace {

TEST(Kdl, TwoLinkArmClosedFormMatchesKdl) {
  using Arm = ictl::TwoLinkArm<double>;
  const ictl_bench::kdl::ArmBodies b;
  const Arm::DynParams theta =
      Arm::dynamics_from_bodies(b.m1, b.m2, b.l1, b.lc1, b.lc2, b.I1, b.I2, b.g);
  ictl_bench::kdl::Dynamics kdl(ictl_bench::kdl::arm_chain(b), ictl_bench::kdl::arm_gravity(b));
  ictl_bench::kdl::InverseDynamics rne(ictl_bench::kdl::arm_chain(b),
                                       ictl_bench::kdl::arm_gravity(b));
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector2d q(u(gen), u(gen)), qd(u(gen), u(gen)), qdd(u(gen), u(gen));
    const auto t = Arm::workspace(q);
    Eigen::Matrix2d M;
    Eigen::Vector2d c, g, tau;
    kdl.inertia(q, M);
    kdl.coriolis(q, qd, c);
    kdl.gravity(q, g);
    rne.torque(q, qd, qdd, tau);
    EXPECT_LT((M - Arm::inertia(t, theta)).norm(), 1e-12);
    EXPECT_LT((c - Arm::coriolis(t, qd, theta)).norm(), 1e-11);
    EXPECT_LT((g - Arm::gravity(t, theta)).norm(), 1e-11);
    EXPECT_LT((tau - Arm::dynamic_regressor(t, qd, qdd) * theta).norm(), 1e-10);
  }
}

TEST(Kdl, RotradiClosedFormMatchesKdl) {
  const ictl::Rotradi<> r;
  ictl_bench::kdl::Dynamics kdl(ictl_bench::kdl::rotradi_chain(),
                                ictl_bench::kdl::rotradi_gravity());
  std::mt19937 gen(2);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d q(u(gen), u(gen), u(gen)), qd(u(gen), u(gen), u(gen));
    const auto t = r.workspace(q);
    Eigen::Matrix3d M;
    Eigen::Vector3d c, g;
    kdl.inertia(q, M);
    kdl.coriolis(q, qd, c);
    kdl.gravity(q, g);
    EXPECT_LT((M - r.inertia(t)).norm(), 1e-12) << "q = " << q.transpose();
    EXPECT_LT((c - r.coriolis(t, qd)).norm(), 1e-11);
    EXPECT_LT((g - r.gravity(t)).norm(), 1e-11);
  }
}

}  // namespace
