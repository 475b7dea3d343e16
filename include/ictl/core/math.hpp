// Small numerical helpers shared by the potentials and the saturation functions.
#pragma once

#include <cmath>

namespace ictl::detail {

/// ln cosh(a), accurate for tiny |a| and without overflow for huge |a|.
template <typename Scalar>
Scalar log_cosh(Scalar a) {
  const Scalar b = std::abs(a);
  if (b < Scalar(20)) {
    const Scalar s = std::sinh(b / Scalar(2));
    return std::log1p(Scalar(2) * s * s);  // cosh(b) = 1 + 2 sinh^2(b/2)
  }
  return b - std::log(Scalar(2)) + std::log1p(std::exp(Scalar(-2) * b));
}

}  // namespace ictl::detail
