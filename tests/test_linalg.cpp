// ictl::linalg on seeded random matrices of the sizes the library uses (2, 3, 4, 7), checked
// against what defines each result (the residual of a solve, A A^-1 = I, the spectrum a matrix was
// built with) rather than against another solver, and on singular, indefinite and non-finite
// inputs.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "ictl/core/linalg.hpp"
#include "ictl/core/rotation.hpp"

namespace {

template <int n>
using Mat = Eigen::Matrix<double, n, n>;

template <int n>
Mat<n> random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat<n> A;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      A(i, j) = u(rng);
    }
  }
  return A;
}

// A random orthogonal matrix: modified Gram-Schmidt on a random one.
template <int n>
Mat<n> random_orthogonal(std::mt19937& rng) {
  Mat<n> Q = random_matrix<n>(rng);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < j; ++k) {
      Q.col(j) -= Q.col(k).dot(Q.col(j)) * Q.col(k);
    }
    Q.col(j).normalize();
  }
  return Q;
}

template <int n>
void check_size(int trials) {
  std::mt19937 rng(7 + n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int k = 0; k < trials; ++k) {
    // A known spectrum: Q diag(l) Q^T. Positive with a condition number up to 1e4 (an arm's M
    // spans that) for the symmetric solves, of both signs for the eigenvalues.
    const Mat<n> Q = random_orthogonal<n>(rng);
    Eigen::Matrix<double, n, 1> l, pos;
    for (int i = 0; i < n; ++i) {
      l(i) = 10 * u(rng);
      pos(i) = std::pow(10.0, 2 * (u(rng) + 1));  // [1, 1e4]
    }
    const Mat<n> S = Q * pos.asDiagonal() * Q.transpose();
    const Mat<n> H = Q * l.asDiagonal() * Q.transpose();
    const Mat<n> G = random_matrix<n>(rng);
    const Eigen::Matrix<double, n, 2> B = Eigen::Matrix<double, n, 2>::Random();

    // Backward stable: residuals of a few eps ||A|| ||x||.
    const Eigen::Matrix<double, n, 2> xs = ictl::linalg::solve_symmetric(S, B);
    EXPECT_LE((S * xs - B).norm(), 20 * n * eps * S.norm() * xs.norm()) << "n = " << n;
    const Eigen::Matrix<double, n, 2> xg = ictl::linalg::solve(G, B);
    EXPECT_LE((G * xg - B).norm(), 20 * n * eps * G.norm() * xg.norm()) << "n = " << n;
    const Mat<n> Si = ictl::linalg::inverse_symmetric(S);
    EXPECT_LE((S * Si - Mat<n>::Identity()).norm(), 20 * n * eps * S.norm() * Si.norm());
    EXPECT_TRUE(ictl::linalg::positive_definite(S));
    const bool invertible = ictl::linalg::PartialPivLu<double, n>(G).invertible();
    EXPECT_TRUE(invertible);

    // Eigenvalues ascending, to a few ulps of ||A||.
    Eigen::Matrix<double, n, 1> sorted = l;
    std::sort(sorted.data(), sorted.data() + n);
    const Eigen::Matrix<double, n, 1> e = ictl::linalg::symmetric_eigenvalues(H);
    EXPECT_LE((e - sorted).cwiseAbs().maxCoeff(), 20 * n * eps * H.norm()) << "n = " << n;
    // ... and their vectors: H V = V diag(values), V orthonormal.
    const auto ev = ictl::linalg::symmetric_eigen(H);
    EXPECT_EQ(ev.values, e);
    EXPECT_LE((H * ev.vectors - ev.vectors * ev.values.asDiagonal()).norm(),
              20 * n * eps * H.norm())
        << "n = " << n;
    EXPECT_LE((ev.vectors.transpose() * ev.vectors - Mat<n>::Identity()).norm(), 20 * n * eps);
    EXPECT_EQ(ictl::linalg::positive_definite(H), sorted(0) > 0);
  }
}

TEST(Linalg, SolvesInversesAndEigenvaluesAtEverySizeInUse) {
  check_size<2>(200);
  check_size<3>(200);
  check_size<4>(200);
  check_size<7>(200);
}

TEST(Linalg, EigenvaluesOfDiagonalAndRepeatedSpectraAreExact) {
  const Eigen::Vector3d d(3.0, -1.0, 2.0);
  const Eigen::Vector3d l = ictl::linalg::symmetric_eigenvalues(Eigen::Matrix3d(d.asDiagonal()));
  EXPECT_EQ(l, Eigen::Vector3d(-1.0, 2.0, 3.0));
  // A rotated multiple of the identity: one eigenvalue, three times.
  Eigen::Matrix3d R;  // a rotation about z, then about x
  R << std::cos(0.7), -std::sin(0.7), 0, std::sin(0.7), std::cos(0.7), 0, 0, 0, 1;
  R = (Eigen::Matrix3d() << 1, 0, 0, 0, std::cos(1.1), -std::sin(1.1), 0, std::sin(1.1),
       std::cos(1.1))
          .finished() *
      R;
  const Eigen::Vector3d m =
      ictl::linalg::symmetric_eigenvalues(Eigen::Matrix3d(R * 5.0 * R.transpose()));
  EXPECT_NEAR((m - Eigen::Vector3d::Constant(5.0)).cwiseAbs().maxCoeff(), 0.0, 1e-14);
}

TEST(Linalg, SingularIndefiniteAndNonFiniteInputsAreReportedNotHidden) {
  Eigen::Matrix3d singular;
  singular << 1, 2, 3, 2, 4, 6, 1, 0, 1;  // row 2 = 2 row 1
  const bool invertible = ictl::linalg::PartialPivLu<double, 3>(singular).invertible();
  EXPECT_FALSE(invertible);
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;  // eigenvalues -1, 3
  EXPECT_FALSE(ictl::linalg::positive_definite(indefinite));
  EXPECT_FALSE(ictl::linalg::positive_definite(Eigen::Matrix2d::Zero()));
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(1, 0) = bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ictl::linalg::positive_definite(bad));
  EXPECT_FALSE(ictl::linalg::symmetric_eigenvalues(bad).allFinite());
  EXPECT_FALSE(ictl::linalg::solve_symmetric(bad, Eigen::Vector3d::Ones()).allFinite());
  EXPECT_FALSE(ictl::linalg::solve(bad, Eigen::Vector3d::Ones()).allFinite());
  bad(1, 0) = bad(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ictl::linalg::positive_definite(bad));
  EXPECT_FALSE(ictl::linalg::symmetric_eigenvalues(bad).allFinite());
  // A zero pivot gives a non-finite solution rather than a plausible wrong one.
  EXPECT_FALSE(ictl::linalg::solve(singular, Eigen::Vector3d::Ones()).allFinite());
}

}  // namespace

// --- The orientation error of the pose tasks (core/rotation.hpp) ----------------------------

namespace {

Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

}  // namespace

TEST(OrientationError, IsTheRotationVectorThatTakesRToRdTheShortWay) {
  const double deg = M_PI / 180;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  // 179 degrees about z: e = +179 degrees z; 181 degrees: the short way, -179 degrees z.
  const Eigen::Vector3d e179 = ictl::orientation_error<double>(rz(179 * deg) * R, R);
  const Eigen::Vector3d e181 = ictl::orientation_error<double>(rz(181 * deg) * R, R);
  EXPECT_LT((e179 - 179 * deg * Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((e181 + 179 * deg * Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // q and -q are the same rotation.
  const Eigen::Quaterniond q(R), qd(rz(181 * deg) * R);
  const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_LT((ictl::orientation_error(qd, minus_q) - e181).norm(), 1e-12);
  EXPECT_LT((ictl::orientation_error(qd, q) - e181).norm(), 1e-12);
  // Seeded random pairs: exp([e]x) R = R_d, |e| <= pi; tiny errors without loss of precision.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(gen), u(gen), u(gen)).normalized();
    const double angle = (k < 100 ? 1e-9 : M_PI) * std::abs(u(gen));
    const Eigen::Matrix3d Rk = Eigen::Quaterniond::UnitRandom().matrix();
    const Eigen::Matrix3d Rd = Eigen::AngleAxisd(angle, axis).matrix() * Rk;
    const Eigen::Vector3d e = ictl::orientation_error<double>(Rd, Rk);
    EXPECT_LE(e.norm(), M_PI + 1e-12);
    EXPECT_LT((ictl::rotation_of<double>(e) * Rk - Rd).norm(), 1e-12) << k;
    if (angle < 3.1) {  // away from pi, the vector itself is unique
      EXPECT_LT((e - angle * axis).norm(), 1e-12 * std::max(1.0, angle)) << k;
    }
  }
  // Small errors: the first-order error vee(R_d R^T - R R_d^T) / 2 of the peers' controllers.
  const Eigen::Matrix3d Rd = Eigen::AngleAxisd(1e-4, Eigen::Vector3d(0, 1, 1).normalized()) * R;
  const Eigen::Matrix3d S = Rd * R.transpose() - R * Rd.transpose();
  const Eigen::Vector3d vee(S(2, 1) / 2, S(0, 2) / 2, S(1, 0) / 2);
  EXPECT_LT((ictl::orientation_error<double>(Rd, R) - vee).norm(), 1e-11);
  EXPECT_FALSE(ictl::orientation_error<double>(Rd * NAN, R).allFinite());
}

// The 5-row task's tilt error: the shortest rotation taking the axis a to a_d, perpendicular to
// both, of the angle between them; the short way at 179 and 181 degrees; finite when antiparallel.
TEST(OrientationError, TheTiltErrorTurnsTheAxisTheShortWay) {
  const double deg = M_PI / 180;
  const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
  for (const double angle : {1e-9, 0.3, 90 * deg, 179 * deg, 181 * deg}) {
    const Eigen::Vector3d a_d = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * a;
    const Eigen::Vector3d e = ictl::tilt_error<double>(a_d, a);
    const double short_way = angle <= M_PI ? angle : 2 * M_PI - angle;
    EXPECT_NEAR(e.norm(), short_way, 1e-12) << angle;
    EXPECT_LT((ictl::rotation_of<double>(e) * a - a_d).norm(), 1e-12) << angle;
    EXPECT_NEAR(e.dot(a), 0, 1e-15);
  }
  const Eigen::Vector3d flip = ictl::tilt_error<double>(-a, a);
  EXPECT_NEAR(flip.norm(), M_PI, 1e-15);
  EXPECT_LT((ictl::rotation_of<double>(flip) * a + a).norm(), 1e-12);
  EXPECT_LT(ictl::tilt_error<double>(a, 3 * a).norm(), 1e-15);  // normalised, no error
}
