// The generic chain: built from the papers' body data it is the closed forms TwoLinkArm, Scara and
// Rotradi (every function to round-off, the regressors' products equal); it passes its own model
// check; fixed joints merge exactly; the certified bounds hold at 10^5 configurations; every
// description it cannot represent is rejected by name.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include "ictl/core/rotation.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/models/check.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#include "ictl/models/two_link_arm.hpp"
#include "support/rejection.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Arm = ictl::TwoLinkArm<double>;
using ArmChain = ictl::ChainModel<double, 2, 2, 2>;
using Chain3 = ictl::ChainModel<double, 3>;

ArmChain arm_chain() {
  return ArmChain(ictl::chains::two_link_arm(), ictl::chains::planar_xz(),
                  {ictl::UncertainTranslation{"joint2", Vec3(0, 0, -1)},
                   ictl::UncertainTranslation{"tool", Vec3(0, 0, -1)}});
}
Arm arm_closed() { return Arm(Arm::table1_kinematics(), Arm::Bodies().theta_d(), Arm::Friction()); }

// |a - b|_inf / (1 + |b|_inf): relative for large values.
template <class A, class B>
double rel(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

constexpr double kRoundOff = 1e-12;

TEST(Chain, TheTwoLinkArmIsTheClosedForm) {
  const Arm arm = arm_closed();
  const ArmChain chain = arm_chain();
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q(u(gen), u(gen)), qd(u(gen), u(gen)), qdd(u(gen), u(gen)), fe(u(gen), u(gen));
    const Vec2 th(0.45 * (1 + 0.2 * u(gen)), 0.45 * (1 + 0.2 * u(gen)));  // an estimate
    const auto t = arm.workspace(q);
    const auto w = chain.workspace(q);
    worst = std::max(
        {worst, rel(chain.position(w), arm.position(t)), rel(chain.jacobian(w), arm.jacobian(t)),
         rel(chain.jacobian_dot_qdot(w, qd), arm.jacobian_dot_qdot(t, qd)),
         rel(chain.inertia(w), arm.inertia(t)), rel(chain.coriolis(w, qd), arm.coriolis(t, qd)),
         rel(chain.gravity(w), arm.gravity(t))});
    // At an estimate of the lengths, and the regressors (the same theta_k = (l1, l2)).
    worst = std::max({worst, rel(chain.position(w, th), Arm::position(t, th)),
                      rel(chain.jacobian(w, th), Arm::jacobian(t, th)),
                      rel(chain.jacobian_dot_qdot(w, qd, th), Arm::jacobian_dot_qdot(t, qd, th)),
                      rel(chain.kinematic_regressor(w, qd), Arm::kinematic_regressor(t, qd)),
                      rel(chain.contact_regressor(w, fe), Arm::contact_regressor(t, fe)),
                      rel(chain.known_velocity(w, qd), Vec2::Zero().eval())});
    // Different dynamic parameterisations (10 per body against the paper's 5): their products.
    worst = std::max(worst, rel(chain.dynamic_regressor(w, qd, qdd) * chain.dynamic_parameters(),
                                Arm::dynamic_regressor(t, qd, qdd) * arm.dynamic_parameters()));
  }
  std::printf("2-DOF arm: largest relative difference %.3g\n", worst);
  EXPECT_LT(worst, kRoundOff);
  EXPECT_EQ(chain.kinematic_parameters(), Arm::table1_kinematics());
  // The certified bounds are the closed form's own (Property 1-2 of [SS] for this arm).
  const auto& b = Arm::Bodies();
  EXPECT_NEAR(chain.gravity_bound()(0), b.g * (b.m1 * b.lc1 + b.m2 * (b.l1 + b.lc2)), 1e-12);
  EXPECT_NEAR(chain.jacobian_bound()(0), b.l1 + b.l2, 1e-15);
  EXPECT_NEAR(chain.jacobian_bound()(1), b.l2, 1e-15);
}

template <class Closed>
double largest_difference(const Closed& closed, const Chain3& chain, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen)), qd(u(gen), u(gen), u(gen));
    const auto t = closed.workspace(q);
    const auto w = chain.workspace(q);
    worst = std::max({worst, rel(chain.position(w), closed.position(t)),
                      rel(chain.jacobian(w), closed.jacobian(t)),
                      rel(chain.inertia(w), closed.inertia(t)),
                      rel(chain.coriolis(w, qd), closed.coriolis(t, qd)),
                      rel(chain.gravity(w), closed.gravity(t))});
  }
  return worst;
}

TEST(Chain, TheScaraAndRotradiAreTheClosedForms) {
  const Chain3 scara(ictl::chains::scara()), rotradi(ictl::chains::rotradi());
  const double ds = largest_difference(ictl::Scara<>(), scara, 4);
  const double dr = largest_difference(ictl::Rotradi<>(), rotradi, 5);
  std::printf("SCARA %.3g, ROTRADI %.3g\n", ds, dr);
  EXPECT_LT(ds, kRoundOff);
  EXPECT_LT(dr, kRoundOff);
  // [SS] Section 5.1's bounds: the SCARA's exactly; ROTRADI's B_g exactly, B_J1 looser (the
  // chain's bound 1.15 m does not know that the offset d is orthogonal to the arm plane; 0.934 m
  // is the paper's).
  EXPECT_LT((scara.gravity_bound() - ictl::Scara<>().gravity_bound()).norm(), 1e-12);
  EXPECT_LT((scara.jacobian_bound() - ictl::Scara<>().jacobian_bound()).norm(), 1e-12);
  EXPECT_LT((rotradi.gravity_bound() - ictl::Rotradi<>().gravity_bound()).norm(), 1e-12);
  EXPECT_NEAR(rotradi.jacobian_bound()(0), 0.25 + 0.45 + 0.45, 1e-12);
  EXPECT_LT(
      (rotradi.jacobian_bound().tail<2>() - ictl::Rotradi<>().jacobian_bound().tail<2>()).norm(),
      1e-12);
  // The friction of the description reaches the plant.
  EXPECT_EQ(scara.friction().coulomb_positive(), Vec3(6.571, 1.008, 0.7));
  EXPECT_EQ(rotradi.friction().viscous(), Vec3(1.0, 2.288, 0.175));
}

TEST(Chain, PassesItsOwnModelCheck) {
  ictl::ChainDescription geared = ictl::chains::rotradi();  // with rotor inertias on every joint
  for (std::size_t k = 0; k < geared.joints.size(); ++k) {
    geared.joints[k].armature = 0.2 / static_cast<double>(k + 1);
  }
  for (const auto& r :
       {ictl::check_model(arm_chain()), ictl::check_model(Chain3(ictl::chains::rotradi())),
        ictl::check_model(Chain3(geared))}) {
    EXPECT_TRUE(r.ok()) << r.report();
  }
  ictl::ModelCheckSettings<3> s;
  s.q_min(2) = 0;
  s.q_max(2) = 0.6;
  const auto r = ictl::check_model(Chain3(ictl::chains::scara()), s);
  EXPECT_TRUE(r.ok()) << r.report();
}

TEST(Chain, AFixedJointMergesExactly) {
  // ROTRADI's forearm split in two halves joined by a fixed joint turned by 30 degrees about y,
  // and a massless tool frame after it: the same model as the one-body forearm.
  ictl::ChainDescription d = ictl::chains::rotradi();
  const ictl::ChainBody forearm = d.bodies[2];
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitY()).toRotationMatrix();
  const Vec3 p(0.01, -0.02, -0.2);
  ictl::ChainBody a = forearm, b = forearm;
  a.name = "forearm_a";
  b.name = "forearm_b";
  a.mass = 0.4 * forearm.mass;
  b.mass = 0.6 * forearm.mass;
  // Masses and first moments split so the halves add up to the forearm: b's COM in its frame.
  a.com = forearm.com + Vec3(0.03, 0.0, 0.05);
  const Vec3 cb_parent = (forearm.mass * forearm.com - a.mass * a.com) / b.mass;
  b.com = R.transpose() * (cb_parent - p);
  // Inertias: a's and b's about their COMs so the sum about the common COM is the forearm's.
  a.inertia = 0.4 * forearm.inertia;
  auto shift = [](double m, const Vec3& v) {
    return Eigen::Matrix3d(m * (v.squaredNorm() * Eigen::Matrix3d::Identity() - v * v.transpose()));
  };
  const Eigen::Matrix3d rest = forearm.inertia - a.inertia - shift(a.mass, a.com - forearm.com) -
                               shift(b.mass, cb_parent - forearm.com);
  b.inertia = R.transpose() * rest * R;
  ictl::ChainJoint fixed;
  fixed.name = "split";
  fixed.kind = ictl::JointKind::fixed;
  fixed.rotation = R;
  fixed.translation = p;
  ictl::ChainJoint flange = fixed;
  flange.name = "flange";
  flange.rotation.setIdentity();
  flange.translation.setZero();
  ictl::ChainDescription split = d;
  split.joints.push_back(fixed);
  split.joints.push_back(flange);
  split.bodies[2] = a;
  split.bodies.push_back(b);
  split.bodies.push_back(
      ictl::ChainBody{"flange_frame", 0.0, Vec3::Zero(), Eigen::Matrix3d::Zero()});
  split.tool = R.transpose() * (d.tool - p);  // the same point, in the last fixed frame
  const Chain3 one(d), two(split);
  std::mt19937 gen(6);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen)), qd(u(gen), u(gen), u(gen)), qdd(u(gen), u(gen), u(gen));
    const auto w1 = one.workspace(q);
    const auto w2 = two.workspace(q);
    worst = std::max({worst, rel(two.position(w2), one.position(w1)),
                      rel(two.orientation(w2), Eigen::Matrix3d(one.orientation(w1) * R)),
                      rel(two.angular_jacobian(w2), one.angular_jacobian(w1)),
                      rel(two.inertia(w2), one.inertia(w1)),
                      rel(two.inverse_dynamics(w2, qd, qdd), one.inverse_dynamics(w1, qd, qdd))});
  }
  std::printf("split forearm against the one-body forearm: %.3g\n", worst);
  EXPECT_LT(worst, kRoundOff);
}

TEST(Chain, TheAngularRowsAreTheToolFramesAngularVelocity) {
  // ROTRADI (revolute) and the SCARA (a prismatic joint among revolute ones), each with a tool
  // frame turned arbitrarily: J_omega qd and (dJ_omega/dt) qd against central differences of
  // R(q) and J_omega(q) along qd; every entry of J_omega within the certified bound 1.
  const Eigen::Matrix3d Rt =
      Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  double worst_w = 0, worst_a = 0, largest = 0;
  for (ictl::ChainDescription d : {ictl::chains::rotradi(), ictl::chains::scara()}) {
    d.tool_rotation = Rt;
    const Chain3 c(d);
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int k = 0; k < 200; ++k) {
      const Vec3 q(u(gen), u(gen), 0.1 * u(gen)), qd(u(gen), u(gen), u(gen));
      const double h = 1e-5;
      const auto w = c.workspace(q), wp = c.workspace(q + h * qd), wm = c.workspace(q - h * qd);
      const Vec3 omega_fd =
          ictl::orientation_error<double>(c.orientation(wp), c.orientation(wm)) / (2 * h);
      const Vec3 alpha_fd = (c.angular_jacobian(wp) - c.angular_jacobian(wm)) * qd / (2 * h);
      worst_w = std::max(worst_w, (c.angular_jacobian(w) * qd - omega_fd).norm());
      worst_a = std::max(worst_a, (c.angular_jacobian_dot_qdot(w, qd) - alpha_fd).norm());
      largest = std::max(largest, c.angular_jacobian(w).cwiseAbs().maxCoeff());
      EXPECT_LT((c.orientation(w) - c.workspace(q).R0[2] * Rt).norm(), 1e-15);
    }
  }
  std::printf("angular rows against central differences: omega %.3g, bias %.3g; max |J_w| %.3g\n",
              worst_w, worst_a, largest);
  EXPECT_LT(worst_w, 1e-8);
  EXPECT_LT(worst_a, 1e-8);
  EXPECT_LE(largest, 1.0 + 1e-15);
  // A tool frame that is not a rotation is rejected by name.
  ictl::ChainDescription bad = ictl::chains::rotradi();
  bad.tool_rotation(0, 0) = 2;
  EXPECT_NE(ictl_support::rejection([&] { Chain3 c(bad); }).find("tool_rotation"),
            std::string::npos);
}

TEST(Chain, TheCertifiedBoundsAreNeverExceeded) {
  // 10^5 configurations each, within the limits: |g_i| <= B_gi, ||J_i^T|| <= B_Ji. The sampled
  // extremes are reported beside the bounds (they are what sampled_bounds returns).
  auto check = [](const auto& chain, const char* name) {
    const auto s = chain.sampled_bounds(100000, 7);
    const Eigen::IOFormat row(4, Eigen::DontAlignCols, ", ", ", ");
    std::cout << name << ": B_g = (" << chain.gravity_bound().transpose().format(row)
              << ") sampled (" << s.gravity.transpose().format(row) << "); B_J = ("
              << chain.jacobian_bound().transpose().format(row) << ") sampled ("
              << s.jacobian.transpose().format(row) << ")\n";
    EXPECT_TRUE((s.gravity.array() <= chain.gravity_bound().array() * (1 + 1e-12) + 1e-12).all())
        << name;
    EXPECT_TRUE((s.jacobian.array() <= chain.jacobian_bound().array() * (1 + 1e-12)).all()) << name;
  };
  check(arm_chain(), "2-DOF arm");
  check(Chain3(ictl::chains::scara()), "SCARA");
  check(Chain3(ictl::chains::rotradi()), "ROTRADI");
}

// --- Rejections, each with its message ----------------------------------------------------------

std::string rejection_of(const ictl::ChainDescription& d) {
  return ictl_support::rejection([&] { Chain3 c(d); });
}

TEST(Chain, EveryDescriptionItCannotRepresentIsRejectedByName) {
  auto expect = [](const ictl::ChainDescription& d, const std::string& part) {
    const std::string msg = rejection_of(d);
    EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg;
  };
  ictl::ChainDescription d = ictl::chains::rotradi();
  d.joints[1].axis.setZero();
  expect(d, "joint 'joint2': the axis is zero");
  d = ictl::chains::rotradi();
  d.bodies[2].mass = -1;
  expect(d, "body 'forearm': mass = -1 must be > 0");
  d = ictl::chains::rotradi();
  d.bodies[1].inertia = Vec3(0.1, 0.1, 0.5).asDiagonal();
  expect(d, "body 'upper_arm': the inertia violates the triangle inequality");
  d = ictl::chains::rotradi();
  d.bodies[1].inertia(0, 0) = -0.1;
  expect(d, "body 'upper_arm': the inertia tensor has a negative principal moment");
  d = ictl::chains::rotradi();
  d.bodies[0].inertia(0, 1) = 0.3;
  expect(d, "body 'column': the inertia tensor is not symmetric");
  d = ictl::chains::rotradi();
  d.joints[2].rotation(0, 0) = 2;
  expect(d, "joint 'joint3': the rotation is not a proper orthonormal matrix");
  d = ictl::chains::rotradi();
  d.joints[0].lower = 1;
  d.joints[0].upper = -1;
  expect(d, "joint 'joint1': limits lower = 1 > upper = -1");
  d = ictl::chains::rotradi();
  d.joints[0].viscous = -1;
  expect(d, "joint 'joint1': friction (viscous -1");
  d = ictl::chains::rotradi();
  d.joints[2].kind = ictl::JointKind::fixed;
  expect(d, "2 moving joints, but the model has N = 3");
  d = ictl::chains::rotradi();
  d.bodies[2] = ictl::ChainBody{"empty", 0.0, Vec3::Zero(), Eigen::Matrix3d::Zero()};
  expect(d, "body 'empty' of joint 'joint3' has no mass");
  d = ictl::chains::rotradi();
  d.bodies.pop_back();
  expect(d, "3 joints but 2 bodies");
  d = ictl::chains::rotradi();
  d.bodies[2].com(0) = NAN;
  expect(d, "body 'forearm': mass, centre of mass and inertia must be finite");
  // Kinematic parameters and the task map.
  auto with = [](const std::string& frame, const Vec3& dir) {
    return ictl_support::rejection([&] {
      ictl::ChainModel<double, 3, 3, 1> c(ictl::chains::rotradi(), Eigen::Matrix3d::Identity(),
                                          {ictl::UncertainTranslation{frame, dir}});
    });
  };
  EXPECT_NE(with("elbow", Vec3::UnitZ()).find("no moving joint named 'elbow'"), std::string::npos);
  EXPECT_NE(with("tool", Vec3::Zero()).find("the direction is zero"), std::string::npos);
  EXPECT_EQ(with("tool", Vec3::UnitZ()), "accepted");
  const std::string task = ictl_support::rejection([] {
    Eigen::Matrix<double, 2, 3> S;
    S << 1, 0, 0, 1, 0, 0;
    ictl::ChainModel<double, 3, 2> c(ictl::chains::rotradi(), S, {});
  });
  EXPECT_NE(task.find("the task map S must have orthonormal rows"), std::string::npos) << task;
  EXPECT_EQ(rejection_of(ictl::chains::rotradi()), "accepted");
}

}  // namespace
