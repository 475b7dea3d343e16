// Every property of generalized saturation functions listed in [SS] Section 2, on dense grids,
// random points and extreme arguments, for each function of the library.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ictl/saturation/functions.hpp"
#include "support/rejection.hpp"

namespace {

using ictl::HardSaturation;
using ictl::LinearTanhSaturation;
using ictl::TanhSaturation;

// Arguments: a dense grid, random points over many scales, and extremes.
std::vector<double> arguments(double scale) {
  std::vector<double> s;
  for (double v = -20 * scale; v <= 20 * scale; v += scale / 500) {
    s.push_back(v);
  }
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> expo(-300, 300), unit(-1, 1);
  for (int k = 0; k < 20000; ++k) {
    s.push_back(unit(gen) * std::pow(10.0, expo(gen)));
  }
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (double v : {1e300, -1e300, 1e-300, -1e-300, tiny, -tiny, std::numeric_limits<double>::max(),
                   -std::numeric_limits<double>::max(), 0.0}) {
    s.push_back(v);
  }
  return s;
}

template <class Sat>
void check_generalized_saturation(const Sat& sigma, const std::string& name) {
  SCOPED_TRACE(name);
  const double M = sigma.bound();
  const double L = sigma.linear_bound();
  const double dM = sigma.derivative_bound();
  const auto args = arguments(M);
  for (double s : args) {
    const double v = sigma(s);
    ASSERT_TRUE(std::isfinite(v)) << "s = " << s;
    // s sigma(s) > 0 for s != 0, written on signs so that tiny arguments do not underflow.
    if (s != 0) {
      ASSERT_EQ(std::signbit(v), std::signbit(s)) << "s = " << s;
      ASSERT_NE(v, 0.0) << "s = " << s;
    } else {
      ASSERT_EQ(v, 0.0);
    }
    ASSERT_LE(std::abs(v), M) << "s = " << s;
    if (std::abs(s) <= L) {
      ASSERT_EQ(v, s) << "linear range, s = " << s;
    }
    const double d = sigma.derivative(s);
    ASSERT_GE(d, 0.0) << "s = " << s;
    ASSERT_LE(d, dM) << "s = " << s;
  }
  // Non-decreasing everywhere; strictly increasing where claimed (checked where tanh has not
  // rounded to 1 yet, |s| <= L + 15 (M - L)).
  for (std::size_t k = 1; k < args.size(); ++k) {
    const double a = args[k - 1], b = args[k];
    if (!(a < b)) {
      continue;  // grid part only: the random part is unordered
    }
    ASSERT_LE(sigma(a), sigma(b)) << a << " " << b;
    if (Sat::strictly_increasing() && std::abs(a) <= L + 15 * (M - L) &&
        std::abs(b) <= L + 15 * (M - L)) {
      ASSERT_LT(sigma(a), sigma(b)) << a << " " << b;
    }
  }
  // D+sigma is the upper-right derivative: matches a forward difference.
  for (double s = -10 * M; s <= 10 * M; s += M / 97) {
    const double h = 1e-7 * (L < M ? M - L : M);  // the tails bend on the scale M - L
    if (std::abs(std::abs(s) - L) < 2 * h) {
      continue;  // a kink of the hard saturation
    }
    EXPECT_NEAR(sigma.derivative(s), (sigma(s + h) - sigma(s)) / h, 1e-5) << "s = " << s;
  }
  // Integral bounds, for several k, and the integral itself against quadrature.
  for (double k : {0.01, 1.0, 37.0, 1550.0}) {
    for (double s = -30 * M / k; s <= 30 * M / k; s += M / k / 13) {
      const double I = sigma.integral(k * s) / k;  // integral_0^s sigma(k r) dr
      const double sk = sigma(k * s);
      EXPECT_LE(sk * sk / (2 * k * dM), I * (1 + 1e-12) + 1e-300) << "k = " << k << " s = " << s;
      EXPECT_LE(I, k * dM * s * s / 2 * (1 + 1e-12) + 1e-300) << "k = " << k << " s = " << s;
      if (s != 0) {
        EXPECT_GT(I, 0.0);
      }
    }
  }
  for (double s : {-7.3 * M, -0.4 * M, 0.2 * M, 0.95 * M, 3.1 * M}) {
    const int n = 20000;
    double q = 0;
    for (int i = 0; i < n; ++i) {
      q += sigma((i + 0.5) * s / n) * s / n;  // midpoint rule
    }
    EXPECT_NEAR(sigma.integral(s), q, 1e-6 * M * M) << "s = " << s;
  }
  EXPECT_TRUE(std::isfinite(sigma.integral(1e300)));
  EXPECT_GT(sigma.integral(1e6 * M), sigma.integral(1e3 * M));  // -> infinity with s
}

template <class Sat>
void check_inverse(const Sat& sigma) {
  const double M = sigma.bound(), L = sigma.linear_bound();
  for (double s = -(L + 12 * (M - L)); s <= L + 12 * (M - L); s += M / 101) {
    // Rounding of sigma(s) (relative 1e-16 of M) is amplified by 1 / D+sigma(s) in the inverse.
    const double tol = 1e-15 * M / sigma.derivative(s) + 1e-12 * (1 + std::abs(s));
    EXPECT_NEAR(sigma.inverse(sigma(s)), s, tol) << "s = " << s;
  }
}

TEST(Saturation, HardSaturationIsAGeneralizedAndLinearSaturation) {
  for (double M : {1e-3, 1.0, 3.0, 63.5}) {
    check_generalized_saturation(HardSaturation<>(M), "sat, M = " + std::to_string(M));
  }
  EXPECT_EQ(HardSaturation<>(3).linear_bound(), 3.0);
  EXPECT_EQ(HardSaturation<>(3)(-1e300), -3.0);
}

TEST(Saturation, TanhSaturationIsStrictlyIncreasing) {
  for (double M : {1e-3, 1.0, 20.0}) {
    check_generalized_saturation(TanhSaturation<>(M), "tanh, M = " + std::to_string(M));
    check_inverse(TanhSaturation<>(M));
  }
}

TEST(Saturation, LinearTanhSaturationOf34) {
  for (double M : {0.5, 25.0, 63.5}) {
    for (double ratio : {0.1, 0.9, 0.999}) {
      const LinearTanhSaturation<> sigma(ratio * M, M);
      check_generalized_saturation(
          sigma, "(34), M = " + std::to_string(M) + " L/M = " + std::to_string(ratio));
      check_inverse(sigma);
    }
  }
  // Continuous, with continuous derivative, at |s| = L.
  const LinearTanhSaturation<> sigma(18, 20);
  EXPECT_NEAR(sigma(18 + 1e-9), 18 + 1e-9, 1e-12);
  EXPECT_NEAR(sigma.derivative(18 + 1e-9), 1.0, 1e-9);
}

TEST(Saturation, StrictIncreaseAgainstAShiftedArgument) {
  // [SS] Section 2: for strictly increasing sigma, s [sigma(s + eta) - sigma(eta)] > 0 for s != 0.
  const LinearTanhSaturation<> sigma(22.5, 25);
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int k = 0; k < 100000; ++k) {
    const double s = u(gen), eta = u(gen) / 4;
    if (s != 0) {
      ASSERT_GT(s * (sigma(s + eta) - sigma(eta)), 0.0) << s << " " << eta;
    }
  }
}

TEST(Saturation, InvalidParametersAreRejectedWithTheirCondition) {
  const auto message = ictl_support::rejection;
  EXPECT_NE(message([] {
              static_cast<void>(LinearTanhSaturation<>(3, 3));
            }).find("needs 0 < L < M, but L = 3 >= M = 3"),
            std::string::npos);
  EXPECT_NE(message([] { static_cast<void>(LinearTanhSaturation<>(4, 3)); }).find("L = 4 >= M = 3"),
            std::string::npos);
  EXPECT_NE(
      message([] { static_cast<void>(LinearTanhSaturation<>(0, 3)); }).find("L = 0 must be > 0"),
      std::string::npos);
  EXPECT_NE(message([] { static_cast<void>(HardSaturation<>(0)); }).find("M = 0 must be > 0"),
            std::string::npos);
  EXPECT_NE(message([] { static_cast<void>(TanhSaturation<>(-2)); }).find("M = -2 must be > 0"),
            std::string::npos);
  EXPECT_NE(message([] { static_cast<void>(TanhSaturation<>(NAN)); }).find("must be finite"),
            std::string::npos);
  EXPECT_NE(message([] { static_cast<void>(HardSaturation<>(INFINITY)); }).find("must be finite"),
            std::string::npos);
}

}  // namespace
