// The rigid ring of [AI] (42)-(43): a circular wall of radius rho_e about x_o, met from inside. The
// end effector presses into it when ||x - x_o|| > rho_e, and then exerts
//
//   f_e = k_e (||x - x_o|| - rho_e) [cos phi, sin phi]^T,   phi = atan2(x2 - x_o2, x1 - x_o1),
//
// i.e. radially outwards; no force otherwise. atan2 keeps phi in the right quadrant all round.
#pragma once

#include <cmath>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

template <typename Scalar>
class RingSurface {
 public:
  using TaskVector = Vector<Scalar, 2>;

  /// \param centre x_o [m]  \param radius rho_e [m] (> 0)  \param stiffness k_e [N/m] (> 0)
  RingSurface(const TaskVector& centre, Scalar radius, Scalar stiffness)
      : centre_(centre), radius_(radius), stiffness_(stiffness) {
    constexpr const char* where = "ictl::RingSurface";
    detail::require_all_finite(where, "x_o", centre);
    detail::require_positive(where, "rho_e", radius);
    detail::require_positive(where, "k_e", stiffness);
  }

  const TaskVector& centre() const { return centre_; }
  Scalar radius() const { return radius_; }
  Scalar stiffness() const { return stiffness_; }

  /// Penetration ||x - x_o|| - rho_e (negative when free).
  Scalar penetration(const TaskVector& x) const { return (x - centre_).norm() - radius_; }

  /// (42)-(43).
  TaskVector force(const TaskVector& x, const TaskVector& /*xd*/) const {
    const TaskVector d = x - centre_;
    const Scalar depth = d.norm() - radius_;
    if (!(depth > 0)) {
      return TaskVector::Zero();
    }
    const Scalar phi = std::atan2(d(1), d(0));
    return stiffness_ * depth * TaskVector(std::cos(phi), std::sin(phi));
  }

  Scalar potential(const TaskVector& x) const {
    const Scalar depth = penetration(x);
    return depth > 0 ? Scalar(0.5) * stiffness_ * depth * depth : Scalar(0);
  }

 private:
  TaskVector centre_;
  Scalar radius_;
  Scalar stiffness_;
};

}  // namespace ictl
