// ROTRADI, the 3-DOF anthropomorphic arm of [SS] Section 5.1, as reconstructed (the paper takes its
// model from Chavez-Olivares et al. (2012), which is not available; see docs/reproduction.md).
//
// Joint 1 turns about the vertical z axis. With e1 = (cos q1, sin q1, 0), e2 = (-sin q1, cos q1,
// 0): joint 2 sits at d e1 and turns about e1; the upper arm points along u2 = sin q2 e2 - cos q2
// ez; joint 3 sits at its end and turns about e1; the forearm points along u3 = sin q23 e2 - cos
// q23 ez:
//
//   r = l2 sin q2 + l3 sin q23,  x = d cos q1 - r sin q1,  y = d sin q1 + r cos q1,
//   z = -(l2 cos q2 + l3 cos q23).
//
// Inertia: M = sum over bodies of m Jv^T Jv + Jw^T R I R^T Jw, worked out in closed form below; C
// is the Christoffel form, so Mdot - 2C is skew-symmetric. Viscous friction only, as in (1) of
// [SS].
#pragma once

#include <cmath>

#include "ictl/core/math.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/friction.hpp"

namespace ictl {

template <typename Scalar_ = double>
class Rotradi {
 public:
  using Scalar = Scalar_;
  static constexpr int kDof = 3;
  static constexpr int kTaskDim = 3;
  using JointVector = Vector<Scalar, 3>;
  using JointMatrix = Matrix<Scalar, 3, 3>;
  using TaskVector = Vector<Scalar, 3>;
  using Jacobian = Matrix<Scalar, 3, 3>;
  using Friction = JointFriction<Scalar, 3>;

  /// Body data. Inertias are about the body's COM in its link axes: a = joint axis (e1),
  /// c = along the link (u2 or u3), b = c x a. COMs lie on the link axes.
  struct Parameters {
    Scalar d = Scalar(0.25);    ///< lateral offset of the arm plane [m]
    Scalar l2 = Scalar(0.45);   ///< upper arm [m]
    Scalar l3 = Scalar(0.45);   ///< forearm [m]
    Scalar I1zz = Scalar(1.0);  ///< column about z [kg m^2]
    Scalar m2 = Scalar(15.0), lc2 = Scalar(0.261633);
    Scalar I2a = Scalar(0.30), I2b = Scalar(0.30), I2c = Scalar(0.03);
    Scalar m3 = Scalar(3.88), lc3 = Scalar(0.055535);
    Scalar I3a = Scalar(0.093), I3b = Scalar(0.093), I3c = Scalar(0.01);
    JointVector viscous = JointVector(1.0, 2.288, 0.175);  ///< F [N m s/rad]
    Scalar gravity = Scalar(9.81);
  };

  /// Sines and cosines of one configuration (q23 = q2 + q3).
  struct Workspace {
    Scalar s1, c1, s2, c2, s3, c3, s23, c23;
  };

  explicit Rotradi(const Parameters& p = Parameters())
      : p_(p), friction_(p.viscous, JointVector::Zero(), JointVector::Zero()) {
    constexpr const char* where = "ictl::Rotradi";
    detail::require_positive(where, "d", p.d);
    detail::require_positive(where, "l2", p.l2);
    detail::require_positive(where, "l3", p.l3);
    detail::require_positive(where, "I1zz", p.I1zz);
    detail::require_positive(where, "m2", p.m2);
    detail::require_positive(where, "m3", p.m3);
    detail::require_non_negative(where, "lc2", p.lc2);
    detail::require_non_negative(where, "lc3", p.lc3);
    for (Scalar I : {p.I2a, p.I2b, p.I2c, p.I3a, p.I3b, p.I3c}) {
      detail::require_positive(where, "link inertia", I);
    }
    detail::require_non_negative(where, "gravity", p.gravity);
  }

  const Parameters& parameters() const { return p_; }
  const Friction& friction() const { return friction_; }

  static Workspace workspace(const JointVector& q) {
    const auto p = detail::angle_pair(q(1), q(2));
    return Workspace{std::sin(q(0)), std::cos(q(0)), p.sa, p.ca, p.sb, p.cb, p.sab, p.cab};
  }

  TaskVector position(const Workspace& t) const {
    const Scalar r = p_.l2 * t.s2 + p_.l3 * t.s23;
    return TaskVector(p_.d * t.c1 - r * t.s1, p_.d * t.s1 + r * t.c1,
                      -(p_.l2 * t.c2 + p_.l3 * t.c23));
  }

  Jacobian jacobian(const Workspace& t) const {
    const Scalar r = p_.l2 * t.s2 + p_.l3 * t.s23;    // reach, also dz/dq2
    const Scalar rq2 = p_.l2 * t.c2 + p_.l3 * t.c23;  // dr/dq2
    const Scalar rq3 = p_.l3 * t.c23;                 // dr/dq3
    Jacobian J;
    J << -p_.d * t.s1 - r * t.c1, -rq2 * t.s1, -rq3 * t.s1,  //
        p_.d * t.c1 - r * t.s1, rq2 * t.c1, rq3 * t.c1,      //
        0, r, p_.l3 * t.s23;
    return J;
  }

  JointMatrix inertia(const Workspace& t) const {
    const Parameters& p = p_;
    const Scalar b3 = p.l2 * t.s2 + p.lc3 * t.s23;  // reach of the forearm's COM
    JointMatrix M;
    M(0, 0) = p.I1zz + p.m2 * (p.lc2 * p.lc2 * t.s2 * t.s2 + p.d * p.d) +
              p.m3 * (b3 * b3 + p.d * p.d) + p.I2b * t.s2 * t.s2 + p.I2c * t.c2 * t.c2 +
              p.I3b * t.s23 * t.s23 + p.I3c * t.c23 * t.c23;
    M(0, 1) = p.d * (p.m2 * p.lc2 * t.c2 + p.m3 * (p.l2 * t.c2 + p.lc3 * t.c23));
    M(0, 2) = p.d * p.m3 * p.lc3 * t.c23;
    M(1, 1) = p.m2 * p.lc2 * p.lc2 + p.I2a +
              p.m3 * (p.l2 * p.l2 + p.lc3 * p.lc3 + 2 * p.l2 * p.lc3 * t.c3) + p.I3a;
    M(1, 2) = p.m3 * (p.lc3 * p.lc3 + p.l2 * p.lc3 * t.c3) + p.I3a;
    M(2, 2) = p.m3 * p.lc3 * p.lc3 + p.I3a;
    M(1, 0) = M(0, 1);
    M(2, 0) = M(0, 2);
    M(2, 1) = M(1, 2);
    return M;
  }

  /// C(q, qd) in the Christoffel form: C_ij = 1/2 sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)
  /// qd_k.
  JointMatrix coriolis_matrix(const Workspace& t, const JointVector& qd) const {
    JointMatrix D[3];
    inertia_partials(t).expand(D);
    const JointMatrix Mdot = D[1] * qd(1) + D[2] * qd(2);
    JointVector P[3];
    for (int k = 0; k < 3; ++k) {
      P[k] = D[k] * qd;
    }
    JointMatrix C;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        C(i, j) = Scalar(0.5) * (Mdot(i, j) + P[j](i) - P[i](j));
      }
    }
    return C;
  }

  /// C(q, qd) qd = Mdot qd - 1/2 [qd^T dM/dq_i qd]_i, written out over the non-zero partials.
  JointVector coriolis(const Workspace& t, const JointVector& qd) const {
    const Partials d = inertia_partials(t);
    const Scalar w1 = qd(0), w2 = qd(1), w3 = qd(2);
    const Scalar m00 = d.q2_00 * w2 + d.q3_00 * w3;  // Mdot entries
    const Scalar m01 = d.q2_01 * w2 + d.q3_01 * w3;
    const Scalar m02 = d.q2_02 * w2 + d.q3_02 * w3;
    const Scalar m11 = d.q3_11 * w3;
    const Scalar m12 = d.q3_12 * w3;
    const Scalar quad2 = d.q2_00 * w1 * w1 + 2 * w1 * (d.q2_01 * w2 + d.q2_02 * w3);
    const Scalar quad3 = d.q3_00 * w1 * w1 + 2 * w1 * (d.q3_01 * w2 + d.q3_02 * w3) +
                         d.q3_11 * w2 * w2 + 2 * d.q3_12 * w2 * w3;
    return JointVector(m00 * w1 + m01 * w2 + m02 * w3,
                       m01 * w1 + m11 * w2 + m12 * w3 - Scalar(0.5) * quad2,
                       m02 * w1 + m12 * w2 - Scalar(0.5) * quad3);
  }

  JointVector gravity(const Workspace& t) const {
    const Parameters& p = p_;
    const Scalar g3 = p.gravity * p.m3 * p.lc3 * t.s23;
    return JointVector(0, p.gravity * (p.m2 * p.lc2 + p.m3 * p.l2) * t.s2 + g3, g3);
  }

  /// Potential energy U with g = dU/dq: g (m2 z_c2 + m3 z_c3) with the COM heights
  /// z_c2 = -lc2 cos q2, z_c3 = -(l2 cos q2 + lc3 cos q23).
  Scalar potential_energy(const Workspace& t) const {
    const Parameters& p = p_;
    return -p.gravity * ((p.m2 * p.lc2 + p.m3 * p.l2) * t.c2 + p.m3 * p.lc3 * t.c23);
  }

  /// Property 1: |g_i(q)| <= B_gi = (0, g (m2 lc2 + m3 l2 + m3 lc3), g m3 lc3); for the paper's
  /// data (0, 57.7414, 2.1138) N m.
  JointVector gravity_bound() const {
    const Parameters& p = p_;
    return JointVector(0, p.gravity * (p.m2 * p.lc2 + p.m3 * p.l2 + p.m3 * p.lc3),
                       p.gravity * p.m3 * p.lc3);
  }
  /// Property 2: ||J_i^T(q)|| <= B_Ji = (sqrt(d^2 + (l2 + l3)^2), l2 + l3, l3); (0.9341, 0.9, 0.45)
  /// m.
  JointVector jacobian_bound() const {
    const Scalar reach = p_.l2 + p_.l3;
    return JointVector(std::sqrt(p_.d * p_.d + reach * reach), reach, p_.l3);
  }

 private:
  /// The non-zero entries of dM/dq2 and dM/dq3 (upper triangle; M does not depend on q1).
  struct Partials {
    Scalar q2_00, q2_01, q2_02;
    Scalar q3_00, q3_01, q3_02, q3_11, q3_12;

    void expand(JointMatrix (&D)[3]) const {
      D[0].setZero();
      D[1] << q2_00, q2_01, q2_02, q2_01, 0, 0, q2_02, 0, 0;
      D[2] << q3_00, q3_01, q3_02, q3_01, q3_11, q3_12, q3_02, q3_12, 0;
    }
  };

  Partials inertia_partials(const Workspace& t) const {
    const Parameters& p = p_;
    const Scalar b3 = p.l2 * t.s2 + p.lc3 * t.s23;  // reach of the forearm's COM
    const Scalar sc2 = t.s2 * t.c2;
    const Scalar sc23 = t.s23 * t.c23;
    const Scalar arm3 = p.d * p.m3 * p.lc3 * t.s23;
    Partials d{};
    d.q2_00 = 2 * p.m2 * p.lc2 * p.lc2 * sc2 + 2 * p.m3 * b3 * (p.l2 * t.c2 + p.lc3 * t.c23) +
              2 * (p.I2b - p.I2c) * sc2 + 2 * (p.I3b - p.I3c) * sc23;
    d.q2_01 = -p.d * (p.m2 * p.lc2 * t.s2 + p.m3 * p.l2 * t.s2) - arm3;
    d.q2_02 = -arm3;
    d.q3_00 = 2 * p.m3 * b3 * p.lc3 * t.c23 + 2 * (p.I3b - p.I3c) * sc23;
    d.q3_01 = -arm3;
    d.q3_02 = -arm3;
    d.q3_11 = -2 * p.m3 * p.l2 * p.lc3 * t.s3;
    d.q3_12 = -p.m3 * p.l2 * p.lc3 * t.s3;
    return d;
  }

  Parameters p_;
  Friction friction_;
};

}  // namespace ictl
