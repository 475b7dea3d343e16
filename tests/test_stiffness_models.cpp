// The robots of [SS]: the SCARA as printed and the reconstructed ROTRADI. Kinematics against the
// paper's numbers and finite differences; ROTRADI's M, C qd and g against an independent numerical
// Lagrangian built from the body data; Christoffel skew-symmetry (Property 4); the bounds B_g, B_J.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double kDeg = M_PI / 180.0;

template <class Robot>
Mat3 numeric_jacobian(const Robot& r, const Vec3& q) {
  Mat3 J;
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    const Vec3 dq = h * Vec3::Unit(j);
    J.col(j) = (r.position(r.workspace(q + dq)) - r.position(r.workspace(q - dq))) / (2 * h);
  }
  return J;
}

// Mdot - 2C is skew-symmetric (Property 4 of [SS] in joint space), Mdot by finite differences.
template <class Robot>
void expect_christoffel(const Robot& r, const Vec3& q, const Vec3& qd) {
  const double h = 1e-6;
  const Mat3 Mdot =
      (r.inertia(r.workspace(q + h * qd)) - r.inertia(r.workspace(q - h * qd))) / (2 * h);
  const Mat3 N = Mdot - 2 * r.coriolis_matrix(r.workspace(q), qd);
  EXPECT_LT((N + N.transpose()).norm(), 1e-7 * (1 + Mdot.norm()));
  EXPECT_LT((r.coriolis_matrix(r.workspace(q), qd) * qd - r.coriolis(r.workspace(q), qd)).norm(),
            1e-12 * (1 + qd.squaredNorm()));
}

// Property 4 in the task space: xd^T (1/2 Mdot_x - C_x) xd = 0 with M_x = J^-T M J^-1 and
// C_x = [J^-T C - M_x Jdot] J^-1, all derivatives by finite differences along q(t) = q + t qd.
template <class Robot>
void expect_task_space_property4(const Robot& r, const Vec3& q, const Vec3& qd) {
  const double h = 1e-6;
  auto Mx = [&](const Vec3& qq) {
    const auto t = r.workspace(qq);
    const Mat3 Jinv = r.jacobian(t).inverse();
    return Mat3(Jinv.transpose() * r.inertia(t) * Jinv);
  };
  const auto t = r.workspace(q);
  const Mat3 J = r.jacobian(t), Jinv = J.inverse();
  const Mat3 Jdot =
      (r.jacobian(r.workspace(q + h * qd)) - r.jacobian(r.workspace(q - h * qd))) / (2 * h);
  const Mat3 Mdot_x = (Mx(q + h * qd) - Mx(q - h * qd)) / (2 * h);
  const Mat3 Cx = (Jinv.transpose() * r.coriolis_matrix(t, qd) - Mx(q) * Jdot) * Jinv;
  const Vec3 xd = J * qd;
  const double scale = xd.squaredNorm() * (Mdot_x.norm() + Cx.norm()) + 1e-12;
  EXPECT_LT(std::abs(xd.dot((0.5 * Mdot_x - Cx) * xd)) / scale, 1e-6);
}

// --- SCARA -------------------------------------------------------------------------------------

TEST(Scara, InitialJointPositionGivesThePapersInitialPoint) {
  const ictl::Scara<> s;
  const Vec3 x = s.position(s.workspace(Vec3(111.08 * kDeg, -110.46 * kDeg, 0.56)));
  EXPECT_LT((x - Vec3(0.2881, 0.4248, -0.4108)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Scara, JacobianIsThePrintedOneAndTheDerivativeOfTheKinematics) {
  const ictl::Scara<> s;
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 500; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen) / 10);
    EXPECT_LT((s.jacobian(s.workspace(q)) - numeric_jacobian(s, q)).norm(), 1e-8);
    EXPECT_EQ(s.jacobian(s.workspace(q))(2, 2), -1.0);
  }
}

TEST(Scara, DynamicsAsPrintedHaveTheChristoffelProperty) {
  const ictl::Scara<> s;
  std::mt19937 gen(2);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 500; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen) / 10), qd(u(gen), u(gen), u(gen));
    expect_christoffel(s, q, qd);
    if (std::abs(std::sin(q(1))) > 0.1) {
      expect_task_space_property4(s, q, qd);
    }
    EXPECT_GT(s.inertia(s.workspace(q)).llt().info() == Eigen::Success, 0);
  }
  EXPECT_NEAR(s.gravity(s.workspace(Vec3::Zero()))(2), -9.81 * 1.16, 1e-12);
}

TEST(Scara, BoundsFoundBySamplingAreThePapers) {
  const ictl::Scara<> s;
  Vec3 Bg = Vec3::Zero(), BJ = Vec3::Zero();
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j) {
      const Vec3 q(2 * M_PI * i / 200, 2 * M_PI * j / 200, 0.3);
      const auto t = s.workspace(q);
      Bg = Bg.cwiseMax(s.gravity(t).cwiseAbs());
      BJ = BJ.cwiseMax(s.jacobian(t).colwise().norm().transpose());
    }
  }
  EXPECT_LT((Bg - Vec3(0, 0, 11.3796)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((BJ - Vec3(0.9, 0.45, 1.0)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.gravity_bound() - Bg).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.jacobian_bound() - BJ).cwiseAbs().maxCoeff(), 1e-4);
}

// --- ROTRADI -----------------------------------------------------------------------------------

TEST(Rotradi, PaperPointsSingularityAndBounds) {
  const ictl::Rotradi<> r;
  const Vec3 x0 = r.position(r.workspace(Vec3(-5, 95, -95) * kDeg));
  EXPECT_LT((x0 - Vec3(0.2881, 0.4248, -0.4108)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_NEAR(r.jacobian(r.workspace(Vec3(-5, 45, -90) * kDeg)).determinant(), 0.0, 1e-15);
  EXPECT_GT(std::abs(r.jacobian(r.workspace(Vec3(-5, 55, -85) * kDeg)).determinant()), 1e-3);

  Vec3 Bg = Vec3::Zero(), BJ = Vec3::Zero();
  for (int i = 0; i < 180; ++i) {
    for (int j = 0; j < 180; ++j) {
      const Vec3 q(0.3 * i, 2 * M_PI * i / 180, 2 * M_PI * j / 180);
      const auto t = r.workspace(q);
      Bg = Bg.cwiseMax(r.gravity(t).cwiseAbs());
      BJ = BJ.cwiseMax(r.jacobian(t).colwise().norm().transpose());
    }
  }
  std::printf("sampled B_g = (%.5f, %.5f, %.5f) N m, B_J = (%.5f, %.5f, %.5f) m\n", Bg(0), Bg(1),
              Bg(2), BJ(0), BJ(1), BJ(2));
  EXPECT_LT((Bg - Vec3(0, 57.7414, 2.1138)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((BJ - Vec3(0.9341, 0.9, 0.45)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((r.gravity_bound() - Vec3(0, 57.7414, 2.1138)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((r.jacobian_bound() - Vec3(0.9341, 0.9, 0.45)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Rotradi, JacobianIsTheDerivativeOfTheKinematicsAndItsDeterminantIsClosedForm) {
  const ictl::Rotradi<> r;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen));
    const auto t = r.workspace(q);
    EXPECT_LT((r.jacobian(t) - numeric_jacobian(r, q)).norm(), 1e-8);
    // det J = -l2 l3 r sin q3 with r = l2 sin q2 + l3 sin q23: singular at r = 0 or q3 = 0, pi.
    const double reach = 0.45 * std::sin(q(1)) + 0.45 * std::sin(q(1) + q(2));
    EXPECT_NEAR(r.jacobian(t).determinant(), -0.45 * 0.45 * reach * std::sin(q(2)), 1e-12);
  }
}

// An independent model of the same arm: bodies placed by their axes (ROBOTS.md), Jacobians of their
// COM positions and rotations by finite differences, M = sum m Jv^T Jv + Jw^T R I R^T Jw,
// C qd = Mdot qd - 1/2 grad(qd^T M qd), g = grad U.
struct BodyModel {
  ictl::Rotradi<>::Parameters p;

  struct Body {
    Vec3 com;
    Mat3 R;  // columns: the body axes a, b, c
  };
  void bodies(const Vec3& q, Body (&b)[3]) const {
    const Vec3 ez = Vec3::UnitZ();
    const Vec3 e1(std::cos(q(0)), std::sin(q(0)), 0), e2(-std::sin(q(0)), std::cos(q(0)), 0);
    const Vec3 u2 = std::sin(q(1)) * e2 - std::cos(q(1)) * ez;
    const Vec3 u3 = std::sin(q(1) + q(2)) * e2 - std::cos(q(1) + q(2)) * ez;
    b[0].com = Vec3::Zero();
    b[0].R << e1, e2, ez;
    b[1].com = p.d * e1 + p.lc2 * u2;
    b[1].R << e1, u2.cross(e1), u2;
    b[2].com = p.d * e1 + p.l2 * u2 + p.lc3 * u3;
    b[2].R << e1, u3.cross(e1), u3;
  }
  Mat3 inertia(const Vec3& q) const {
    const double h = 1e-6;
    const double mass[3] = {0.0, p.m2, p.m3};
    const Mat3 I[3] = {Vec3(0, 0, p.I1zz).asDiagonal(), Vec3(p.I2a, p.I2b, p.I2c).asDiagonal(),
                       Vec3(p.I3a, p.I3b, p.I3c).asDiagonal()};
    Body b[3], bp[3], bm[3];
    bodies(q, b);
    Mat3 M = Mat3::Zero();
    Eigen::Matrix<double, 3, 3> Jv[3], Jw[3];
    for (int k = 0; k < 3; ++k) {
      bodies(q + h * Vec3::Unit(k), bp);
      bodies(q - h * Vec3::Unit(k), bm);
      for (int i = 0; i < 3; ++i) {
        Jv[i].col(k) = (bp[i].com - bm[i].com) / (2 * h);
        const Mat3 W = ((bp[i].R - bm[i].R) / (2 * h)) * b[i].R.transpose();  // skew(omega)
        Jw[i].col(k) = Vec3(W(2, 1), W(0, 2), W(1, 0));
      }
    }
    for (int i = 0; i < 3; ++i) {
      M += mass[i] * Jv[i].transpose() * Jv[i] +
           Jw[i].transpose() * b[i].R * I[i] * b[i].R.transpose() * Jw[i];
    }
    return M;
  }
  double potential(const Vec3& q) const {
    Body b[3];
    bodies(q, b);
    return p.gravity * (p.m2 * b[1].com(2) + p.m3 * b[2].com(2));
  }
};

TEST(Rotradi, DynamicsAgreeWithANumericalLagrangianOfTheBodies) {
  const ictl::Rotradi<> r;
  const BodyModel body{r.parameters()};
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-3, 3);
  const double h = 1e-4;
  for (int k = 0; k < 200; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen)), qd(u(gen), u(gen), u(gen));
    const auto t = r.workspace(q);
    const Mat3 Mn = body.inertia(q);
    EXPECT_LT((r.inertia(t) - Mn).norm(), 1e-7 * Mn.norm()) << "M at q = " << q.transpose();
    Vec3 g, grad;
    const Mat3 Mdot = (body.inertia(q + h * qd) - body.inertia(q - h * qd)) / (2 * h);
    for (int j = 0; j < 3; ++j) {
      const Vec3 dq = h * Vec3::Unit(j);
      g(j) = (body.potential(q + dq) - body.potential(q - dq)) / (2 * h);
      grad(j) = (qd.dot(body.inertia(q + dq) * qd) - qd.dot(body.inertia(q - dq) * qd)) / (2 * h);
    }
    const Vec3 Cqd = Mdot * qd - 0.5 * grad;
    EXPECT_LT((r.coriolis(t, qd) - Cqd).norm(), 1e-5 * (1 + Cqd.norm()))
        << "C qd at q = " << q.transpose();
    EXPECT_LT((r.gravity(t) - g).norm(), 1e-6 * (1 + g.norm())) << "g at q = " << q.transpose();
  }
}

TEST(Rotradi, ChristoffelFormSatisfiesProperty4) {
  const ictl::Rotradi<> r;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 500; ++k) {
    const Vec3 q(u(gen), u(gen), u(gen)), qd(u(gen), u(gen), u(gen));
    expect_christoffel(r, q, qd);
    if (std::abs(r.jacobian(r.workspace(q)).determinant()) > 1e-2) {
      expect_task_space_property4(r, q, qd);
    }
    EXPECT_EQ(r.inertia(r.workspace(q)).llt().info(), Eigen::Success);
  }
}

TEST(Rotradi, RejectsNonPhysicalParameters) {
  ictl::Rotradi<>::Parameters p;
  p.m2 = -1;
  EXPECT_THROW(ictl::Rotradi<>{p}, std::invalid_argument);
  p = {};
  p.I3c = 0;
  EXPECT_THROW(ictl::Rotradi<>{p}, std::invalid_argument);
  ictl::Scara<>::Parameters t = ictl::Scara<>::paper_parameters();
  t(1) = 2.0;  // theta_3 (theta_1 - theta_3) < theta_2^2
  EXPECT_THROW(ictl::Scara<>{t}, std::invalid_argument);
}

}  // namespace
