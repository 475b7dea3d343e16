// The SCARA of [SS] Section 5.1: two revolute joints in the horizontal plane and a vertical
// prismatic joint (33):
//
//   x = l (cos q1 + cos(q1 + q2)),  y = l (sin q1 + sin(q1 + q2)),  z = z0 - q3,   l = 0.45 m,
//
// with M, C, g and friction f(qd) exactly as printed (theta_1..theta_10). J(3,3) = -1 means
// z = z0 - q3; z0 = 0.1492 m is the offset that puts q(0) = [111.08 deg, -110.46 deg, 0.56 m] at
// the paper's initial point (0.2881, 0.4248, -0.4108) m (x and y agree with the paper already).
#pragma once

#include <cmath>

#include "ictl/core/math.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/friction.hpp"

namespace ictl {

template <typename Scalar_ = double>
class Scara {
 public:
  using Scalar = Scalar_;
  static constexpr int kDof = 3;
  static constexpr int kTaskDim = 3;
  using JointVector = Vector<Scalar, 3>;
  using JointMatrix = Matrix<Scalar, 3, 3>;
  using TaskVector = Vector<Scalar, 3>;
  using Jacobian = Matrix<Scalar, 3, 3>;
  using Parameters = Vector<Scalar, 10>;
  using Friction = JointFriction<Scalar, 3>;

  /// Terms of one configuration shared by every function: ws of q1, q2 and the stroke q3.
  struct Workspace {
    Scalar s1, c1, s2, c2, s12, c12, q3;
  };

  /// theta_1..theta_10 of [SS] Section 5.1.
  static Parameters paper_parameters() {
    Parameters t;
    t << 2.8423, 0.3195, 0.3438, 1.16, 1.158, 6.571, 0.325, 1.008, 0.2, 0.7;
    return t;
  }

  /// \param theta  theta_1..theta_10: inertia (1-4), viscous and Coulomb friction (5-10)
  /// \param link   length of both horizontal links [m]
  /// \param z0     height of the tool tip at q3 = 0 [m]
  /// \param gravity gravitational acceleration [m/s^2]
  explicit Scara(const Parameters& theta = paper_parameters(), Scalar link = Scalar(0.45),
                 Scalar z0 = Scalar(0.1492), Scalar gravity = Scalar(9.81))
      : theta_(theta),
        l_(link),
        z0_(z0),
        gravity_(gravity),
        friction_(JointVector(theta(4), theta(6), theta(8)),
                  JointVector(theta(5), theta(7), theta(9)),
                  JointVector(theta(5), theta(7), theta(9))) {
    constexpr const char* where = "ictl::Scara";
    detail::require_all_finite(where, "theta", theta);
    for (int i = 0; i < 4; ++i) {
      if (!(theta(i) > 0)) {
        detail::fail(where, ": theta_", i + 1, " = ", theta(i), " must be > 0");
      }
    }
    const Scalar margin = theta(2) * (theta(0) - theta(2)) - theta(1) * theta(1);
    if (!(margin > 0)) {
      detail::fail(where,
                   ": theta gives an inertia matrix that is not positive definite at q2 = 0: ",
                   "theta_3 (theta_1 - theta_3) - theta_2^2 = ", margin, " must be > 0");
    }
    detail::require_positive(where, "link", link);
    detail::require_finite(where, "z0", z0);
    detail::require_non_negative(where, "gravity", gravity);
  }

  const Parameters& parameters() const { return theta_; }
  const Friction& friction() const { return friction_; }
  Scalar z0() const { return z0_; }
  Scalar link_length() const { return l_; }
  Scalar gravity_acceleration() const { return gravity_; }

  static Workspace workspace(const JointVector& q) {
    const auto p = detail::angle_pair(q(0), q(1));
    return Workspace{p.sa, p.ca, p.sb, p.cb, p.sab, p.cab, q(2)};
  }

  TaskVector position(const Workspace& t) const {
    return TaskVector(l_ * (t.c1 + t.c12), l_ * (t.s1 + t.s12), z0_ - t.q3);
  }

  Jacobian jacobian(const Workspace& t) const {
    Jacobian J;
    J << -l_ * (t.s1 + t.s12), -l_ * t.s12, 0, l_ * (t.c1 + t.c12), l_ * t.c12, 0, 0, 0, -1;
    return J;
  }

  JointMatrix inertia(const Workspace& t) const {
    const Scalar m12 = theta_(2) + theta_(1) * t.c2;
    JointMatrix M;
    M << theta_(0) + 2 * theta_(1) * t.c2, m12, 0, m12, theta_(2), 0, 0, 0, theta_(3);
    return M;
  }

  /// C(q, qd) of [SS] Section 5.1 (the Christoffel form: Mdot - 2C is skew-symmetric).
  JointMatrix coriolis_matrix(const Workspace& t, const JointVector& qd) const {
    const Scalar h = theta_(1) * t.s2;
    JointMatrix C;
    C << -h * qd(1), -h * (qd(0) + qd(1)), 0, h * qd(0), 0, 0, 0, 0, 0;
    return C;
  }
  JointVector coriolis(const Workspace& t, const JointVector& qd) const {
    const Scalar h = theta_(1) * t.s2;
    return JointVector(-h * (2 * qd(0) + qd(1)) * qd(1), h * qd(0) * qd(0), 0);
  }

  JointVector gravity(const Workspace& /*t*/) const {
    return JointVector(0, 0, -gravity_ * theta_(3));
  }
  /// Potential energy U with g = dU/dq: the quill's -g theta_4 q3 (z = z0 - q3).
  Scalar potential_energy(const Workspace& t) const { return -gravity_ * theta_(3) * t.q3; }

  /// Property 1 and 2 bounds stated in [SS] Section 5.1: |g_i| <= B_gi, ||J_i^T|| <= B_Ji.
  JointVector gravity_bound() const { return JointVector(0, 0, gravity_ * theta_(3)); }
  JointVector jacobian_bound() const { return JointVector(2 * l_, l_, 1); }

 private:
  Parameters theta_;
  Scalar l_;
  Scalar z0_;
  Scalar gravity_;
  Friction friction_;
};

}  // namespace ictl
