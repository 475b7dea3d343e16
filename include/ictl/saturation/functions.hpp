// Generalized saturation functions of [SS] Section 2: non-decreasing, Lipschitz, s sigma(s) > 0 for
// s != 0, |sigma(s)| <= M; a linear saturation for (L, M) also has sigma(s) = s on |s| <= L.
//
// Each function knows its bound M, its linear range L (0 when it has none), the bound sigma'_M of
// its upper-right derivative, whether it is strictly increasing, and gives its value, its
// derivative D+sigma, its integral from 0 (for the Lyapunov function (29)) and, when strictly
// increasing, its inverse (for the equilibrium (27)). A user's own function needs the same members.
#pragma once

#include <cmath>

#include "ictl/core/math.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// sigma(s) = M sat(s / M), sat(v) = sign(v) min(|v|, 1): a linear saturation for (M, M); (35).
template <typename Scalar = double>
class HardSaturation {
 public:
  explicit HardSaturation(Scalar M) : M_(M) {
    detail::require_positive("ictl::HardSaturation", "M", M);
  }

  Scalar bound() const { return M_; }
  Scalar linear_bound() const { return M_; }
  static constexpr Scalar derivative_bound() { return Scalar(1); }
  static constexpr bool strictly_increasing() { return false; }

  /// NaN gives 0: a saturation never passes a non-finite value on.
  Scalar operator()(Scalar s) const {
    if (std::isnan(s)) {
      return Scalar(0);
    }
    return s > M_ ? M_ : (s < -M_ ? -M_ : s);
  }
  /// Upper-right derivative: 1 on [-M, M), 0 elsewhere.
  Scalar derivative(Scalar s) const { return (s >= -M_ && s < M_) ? Scalar(1) : Scalar(0); }
  /// integral_0^s sigma(r) dr (0 for NaN).
  Scalar integral(Scalar s) const {
    const Scalar a = std::abs(s);
    if (std::isnan(s)) {
      return Scalar(0);
    }
    return a <= M_ ? Scalar(0.5) * s * s : M_ * a - Scalar(0.5) * M_ * M_;
  }

 private:
  Scalar M_;
};

/// sigma(s) = M tanh(s / M): strictly increasing, |sigma| < M, sigma'_M = 1, no linear range.
template <typename Scalar = double>
class TanhSaturation {
 public:
  explicit TanhSaturation(Scalar M) : M_(M) {
    detail::require_positive("ictl::TanhSaturation", "M", M);
  }

  Scalar bound() const { return M_; }
  static constexpr Scalar linear_bound() { return Scalar(0); }
  static constexpr Scalar derivative_bound() { return Scalar(1); }
  static constexpr bool strictly_increasing() { return true; }

  /// NaN gives 0: a saturation never passes a non-finite value on.
  Scalar operator()(Scalar s) const {
    if (std::isnan(s)) {
      return Scalar(0);
    }
    // Below 1e-8 M, tanh(s/M) = s/M to double precision; returning s keeps tiny (even denormal)
    // arguments from underflowing to 0 in s / M.
    return std::abs(s) < Scalar(1e-8) * M_ ? s : M_ * detail::tanh(s / M_);
  }
  Scalar derivative(Scalar s) const {
    if (std::isnan(s)) {
      return Scalar(0);
    }
    const Scalar t = std::tanh(s / M_);
    return Scalar(1) - t * t;
  }
  Scalar integral(Scalar s) const {
    return std::isnan(s) ? Scalar(0) : M_ * M_ * detail::log_cosh(s / M_);
  }
  /// sigma^-1(y) for |y| < M.
  Scalar inverse(Scalar y) const { return M_ * std::atanh(y / M_); }

 private:
  Scalar M_;
};

/// The linear saturation with tanh tails of (34), for 0 < L < M:
///   sigma(s) = s                                                  for |s| <= L,
///   sigma(s) = sign(s) L + (M - L) tanh((s - sign(s) L) / (M - L))  for |s| > L.
/// Strictly increasing, |sigma| < M, sigma'_M = 1.
template <typename Scalar = double>
class LinearTanhSaturation {
 public:
  LinearTanhSaturation(Scalar L, Scalar M) : L_(L), M_(M), w_(M - L), inv_w_(Scalar(1) / (M - L)) {
    constexpr const char* where = "ictl::LinearTanhSaturation";
    detail::require_positive(where, "L", L);
    detail::require_positive(where, "M", M);
    if (!(L < M)) {
      detail::fail(where, ": needs 0 < L < M, but L = ", L, " >= M = ", M);
    }
  }

  Scalar bound() const { return M_; }
  Scalar linear_bound() const { return L_; }
  static constexpr Scalar derivative_bound() { return Scalar(1); }
  static constexpr bool strictly_increasing() { return true; }

  /// NaN gives 0: a saturation never passes a non-finite value on.
  Scalar operator()(Scalar s) const {
    const Scalar a = std::abs(s);
    if (a <= L_) {
      return s;
    }
    if (std::isnan(s)) {
      return Scalar(0);
    }
    return std::copysign(L_ + w_ * detail::tanh((a - L_) * inv_w_), s);
  }
  Scalar derivative(Scalar s) const {
    const Scalar a = std::abs(s);
    if (a <= L_) {
      return Scalar(1);
    }
    if (std::isnan(s)) {
      return Scalar(0);
    }
    const Scalar t = std::tanh((a - L_) / (M_ - L_));
    return Scalar(1) - t * t;
  }
  Scalar integral(Scalar s) const {
    const Scalar a = std::abs(s);
    if (a <= L_) {
      return Scalar(0.5) * s * s;
    }
    if (std::isnan(s)) {
      return Scalar(0);
    }
    const Scalar w = M_ - L_;
    return Scalar(0.5) * L_ * L_ + L_ * (a - L_) + w * w * detail::log_cosh((a - L_) / w);
  }
  /// sigma^-1(y) for |y| < M.
  Scalar inverse(Scalar y) const {
    const Scalar a = std::abs(y);
    if (a <= L_) {
      return y;
    }
    const Scalar w = M_ - L_;
    return std::copysign(L_ + w * std::atanh((a - L_) / w), y);
  }

 private:
  Scalar L_;
  Scalar M_;
  Scalar w_;      // M - L, the height of the tanh tail
  Scalar inv_w_;  // 1 / (M - L): the real-time path multiplies
};

}  // namespace ictl
