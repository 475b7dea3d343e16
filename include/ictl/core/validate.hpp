// Construction-time checks. Each failure throws std::invalid_argument naming the parameter, its
// value and the violated condition; nothing here is used on the real-time path.
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace ictl::detail {

template <typename... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream os;
  os.precision(std::numeric_limits<double>::max_digits10 - 2);
  (os << ... << parts);
  throw std::invalid_argument(os.str());
}

/// The value of a gain or bound that has no safe default: NaN, which every check below rejects as
/// "was not set". A user's forgotten field can then never pass for a value.
template <typename Scalar>
constexpr Scalar unset() {
  return std::numeric_limits<Scalar>::quiet_NaN();
}

/// A scalar field that defaults to unset(): rejected by name when left so.
template <typename Scalar>
void require_set(const char* where, const char* name, Scalar value) {
  if (std::isnan(static_cast<double>(value))) {
    fail(where, ": ", name, " was not set (it is NaN)");
  }
}

template <typename Scalar>
void require_finite(const char* where, const char* name, Scalar value) {
  if (!std::isfinite(static_cast<double>(value))) {
    fail(where, ": ", name, " = ", value, " must be finite");
  }
}

template <typename Scalar>
void require_positive(const char* where, const char* name, Scalar value) {
  require_finite(where, name, value);
  if (!(value > Scalar(0))) {
    fail(where, ": ", name, " = ", value, " must be > 0");
  }
}

template <typename Scalar>
void require_non_negative(const char* where, const char* name, Scalar value) {
  require_finite(where, name, value);
  if (!(value >= Scalar(0))) {
    fail(where, ": ", name, " = ", value, " must be >= 0");
  }
}

/// Every entry finite; a vector of NaN (the unset() default) is reported as not set.
template <typename Derived>
void require_all_finite(const char* where, const char* name, const Eigen::MatrixBase<Derived>& v) {
  if (v.size() > 0 && v.array().isNaN().all()) {
    fail(where, ": ", name, " was not set (it is NaN)");
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(static_cast<double>(v(i)))) {
      fail(where, ": ", name, "[", i + 1, "] = ", v(i), " must be finite");
    }
  }
}

/// Entries of a diagonal gain matrix, given as a vector: the matrix is positive definite.
template <typename Derived>
void require_positive_diagonal(const char* where, const char* name,
                               const Eigen::MatrixBase<Derived>& diag) {
  require_all_finite(where, name, diag);
  for (Eigen::Index i = 0; i < diag.size(); ++i) {
    if (!(diag(i) > 0)) {
      fail(where, ": ", name, " must be a positive definite diagonal matrix, but ", name, "(",
           i + 1, ",", i + 1, ") = ", diag(i), " <= 0");
    }
  }
}

/// Entries non-negative (limits, friction levels).
template <typename Derived>
void require_all_non_negative(const char* where, const char* name,
                              const Eigen::MatrixBase<Derived>& v) {
  if (v.size() > 0 && v.array().isNaN().all()) {
    fail(where, ": ", name, " was not set (it is NaN)");
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isnan(static_cast<double>(v(i))) || !(v(i) >= 0)) {
      fail(where, ": ", name, "[", i + 1, "] = ", v(i), " must be >= 0");
    }
  }
}

}  // namespace ictl::detail
