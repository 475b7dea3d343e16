// A flat surface as the spring-like contact (8) of [SS], unilateral: with a point x_s on the
// surface and its unit normal n pointing to the free side, the end effector penetrates by delta =
// n^T (x_s - x) and, while delta > 0, exerts
//
//   f_e = -k_e delta n = k_e n n^T (x - x_s),
//
// i.e. (8) with K_e = k_e n n^T and x_e = x_s; no force otherwise.
//
// Optionally (beyond [SS]) a tangential friction at the contact, regularised Coulomb plus viscous:
// with v_t = (I - n n^T) xd the tool point's sliding velocity, f_n = k_e delta,
//
//   f_e += [mu f_n tanh(|v_t| / v_s) / |v_t| + c] v_t,
//
// the force the tool exerts on the surface along its sliding (the surface's on the tool opposes
// it). It acts at the tool point, so on an arm whose tool point lies beyond the flange it pushes a
// moment about the flange that tilts the tool. No static friction (tanh is zero at rest), so the
// equilibrium (26) and the potential are the frictionless ones.
#pragma once

#include <cmath>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// Tangential friction of a contact: none by default.
template <typename Scalar>
struct ContactFriction {
  Scalar mu = 0;          ///< Coulomb coefficient (>= 0)
  Scalar viscous = 0;     ///< c [N s/m] (>= 0)
  Scalar slip_speed = 0;  ///< v_s of the regularisation [m/s] (> 0 when mu > 0)
  bool any() const { return mu > 0 || viscous > 0; }
};

template <typename Scalar, int M = 3>
class PlaneSurface {
 public:
  using TaskVector = Vector<Scalar, M>;

  /// \param point     a point x_s on the surface [m]
  /// \param normal    normal towards the free side (normalised here; must be non-zero)
  /// \param stiffness k_e [N/m] (> 0)
  PlaneSurface(const TaskVector& point, const TaskVector& normal, Scalar stiffness)
      : PlaneSurface(point, normal, stiffness, ContactFriction<Scalar>()) {}

  /// The same with a tangential friction.
  /// \param point     a point x_s on the surface [m]
  /// \param normal    normal towards the free side (normalised here; must be non-zero)
  /// \param stiffness k_e [N/m] (> 0)
  /// \param friction  mu, c, v_s (see the header)
  PlaneSurface(const TaskVector& point, const TaskVector& normal, Scalar stiffness,
               const ContactFriction<Scalar>& friction)
      : point_(point), normal_(normal), stiffness_(stiffness), friction_(friction) {
    constexpr const char* where = "ictl::PlaneSurface";
    detail::require_non_negative(where, "friction.mu", friction.mu);
    detail::require_finite(where, "friction.mu", friction.mu);
    detail::require_non_negative(where, "friction.viscous", friction.viscous);
    detail::require_finite(where, "friction.viscous", friction.viscous);
    if (friction.mu > 0) {
      detail::require_positive(where, "friction.slip_speed", friction.slip_speed);
    }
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

  const ContactFriction<Scalar>& friction() const { return friction_; }

  TaskVector force(const TaskVector& x, const TaskVector& xd) const {
    const Scalar delta = penetration(x);
    if (!(delta > 0)) {
      return TaskVector::Zero();
    }
    const Scalar f_n = stiffness_ * delta;
    TaskVector f = -f_n * normal_;
    if (friction_.any()) {
      const TaskVector v_t = xd - normal_ * normal_.dot(xd);
      const Scalar s = v_t.norm();
      const Scalar vs = friction_.slip_speed;
      // tanh(s / v_s) / s, which is 1 / v_s at s = 0
      const Scalar coulomb = friction_.mu > 0
                                 ? (s > Scalar(1e-9) * vs ? std::tanh(s / vs) / s : Scalar(1) / vs)
                                 : Scalar(0);
      f += (friction_.mu * f_n * coulomb + friction_.viscous) * v_t;
    }
    return f;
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
  ContactFriction<Scalar> friction_;
};

}  // namespace ictl
