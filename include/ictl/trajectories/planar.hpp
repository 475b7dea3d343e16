// Analytic planar reference paths of [AI] Section 5, with their first two time derivatives.
#pragma once

#include <cmath>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// Lissajous curve (39): x_d = x_o + rho [sin(omega_a t), sin(omega_b t)]^T.
template <typename Scalar>
class LissajousPath {
 public:
  using TaskVector = Vector<Scalar, 2>;

  LissajousPath(const TaskVector& centre, Scalar rho, Scalar omega_a, Scalar omega_b)
      : centre_(centre), rho_(rho), wa_(omega_a), wb_(omega_b) {
    constexpr const char* where = "ictl::LissajousPath";
    detail::require_all_finite(where, "x_o", centre);
    detail::require_positive(where, "rho", rho);
    detail::require_finite(where, "omega_a", omega_a);
    detail::require_finite(where, "omega_b", omega_b);
  }

  TaskReference<Scalar, 2> at(Scalar t) const {
    const Scalar sa = std::sin(wa_ * t), ca = std::cos(wa_ * t);
    const Scalar sb = std::sin(wb_ * t), cb = std::cos(wb_ * t);
    TaskReference<Scalar, 2> r;
    r.x = centre_ + rho_ * TaskVector(sa, sb);
    r.xd = rho_ * TaskVector(wa_ * ca, wb_ * cb);
    r.xdd = -rho_ * TaskVector(wa_ * wa_ * sa, wb_ * wb_ * sb);
    return r;
  }

 private:
  TaskVector centre_;
  Scalar rho_, wa_, wb_;
};

/// Circle (41): x_d = x_o + rho [cos(omega t + phase), -sin(omega t + phase)]^T. phase = 0 is the
/// path as printed in [AI]; phase = pi/2 starts it at the bottom of the circle.
template <typename Scalar>
class CirclePath {
 public:
  using TaskVector = Vector<Scalar, 2>;

  CirclePath(const TaskVector& centre, Scalar rho, Scalar omega, Scalar phase = Scalar(0))
      : centre_(centre), rho_(rho), w_(omega), phase_(phase) {
    constexpr const char* where = "ictl::CirclePath";
    detail::require_all_finite(where, "x_o", centre);
    detail::require_positive(where, "rho", rho);
    detail::require_finite(where, "omega", omega);
    detail::require_finite(where, "phase", phase);
  }

  TaskReference<Scalar, 2> at(Scalar t) const {
    const Scalar a = w_ * t + phase_;
    const Scalar s = std::sin(a), c = std::cos(a);
    TaskReference<Scalar, 2> r;
    r.x = centre_ + rho_ * TaskVector(c, -s);
    r.xd = rho_ * w_ * TaskVector(-s, -c);
    r.xdd = rho_ * w_ * w_ * TaskVector(-c, s);
    return r;
  }

 private:
  TaskVector centre_;
  Scalar rho_, w_, phase_;
};

}  // namespace ictl
