// A flat surface as the spring-like contact (8) of [SS], unilateral: with a point x_s on the
// surface and its unit normal n pointing to the free side, the end effector penetrates by delta =
// n^T (x_s - x) and, while delta > 0, exerts
//
//   f_e = -k_e delta n = k_e n n^T (x - x_s),
//
// i.e. (8) with K_e = k_e n n^T and x_e = x_s; no force otherwise.
#pragma once

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

template <typename Scalar, int M = 3>
class PlaneSurface {
 public:
  using TaskVector = Vector<Scalar, M>;

  /// \param point     a point x_s on the surface [m]
  /// \param normal    normal towards the free side (normalised here; must be non-zero)
  /// \param stiffness k_e [N/m] (> 0)
  PlaneSurface(const TaskVector& point, const TaskVector& normal, Scalar stiffness)
      : point_(point), normal_(normal), stiffness_(stiffness) {
    constexpr const char* where = "ictl::PlaneSurface";
    detail::require_all_finite(where, "point", point);
    detail::require_all_finite(where, "normal", normal);
    detail::require_positive(where, "k_e", stiffness);
    const Scalar len = normal.norm();
    if (!(len > 0)) {
      detail::fail(where, ": normal must be non-zero");
    }
    normal_ /= len;
  }

  const TaskVector& point() const { return point_; }
  const TaskVector& normal() const { return normal_; }
  Scalar stiffness() const { return stiffness_; }

  /// Penetration depth delta (negative when free).
  Scalar penetration(const TaskVector& x) const { return normal_.dot(point_ - x); }

  TaskVector force(const TaskVector& x, const TaskVector& /*xd*/) const {
    const Scalar delta = penetration(x);
    return delta > 0 ? TaskVector(-stiffness_ * delta * normal_) : TaskVector::Zero();
  }

  Scalar potential(const TaskVector& x) const {
    const Scalar delta = penetration(x);
    return delta > 0 ? Scalar(0.5) * stiffness_ * delta * delta : Scalar(0);
  }

  /// d f_e / dx (for equilibrium solves): k_e n n^T in contact, 0 otherwise.
  Matrix<Scalar, M, M> force_gradient(const TaskVector& x) const {
    return penetration(x) > 0 ? Matrix<Scalar, M, M>(stiffness_ * normal_ * normal_.transpose())
                              : Matrix<Scalar, M, M>::Zero();
  }

 private:
  TaskVector point_;
  TaskVector normal_;
  Scalar stiffness_;
};

}  // namespace ictl
