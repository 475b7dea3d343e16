// The 2-DOF direct-drive arm of [AI] Section 5 (Reyes and Kelly, 1997), vertical plane, joint
// angles measured from the downward vertical, counter-clockwise positive:
//
//   x1 =  l1 sin q1 + l2 sin(q1 + q2),   x2 = -l1 cos q1 - l2 cos(q1 + q2).
//
// Every function is linear in its parameter vector, so the controller's estimated model is this
// same model evaluated at the estimates: theta_k = [l1 l2] (Property 1), theta_d of Table 1
// (Property 3).
#pragma once

#include <cmath>
#include <optional>

#include "ictl/core/math.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/friction.hpp"

namespace ictl {

/// Which of the two inverse-kinematics solutions: sign of the elbow angle q2.
enum class Elbow { positive, negative };

template <typename Scalar_ = double>
class TwoLinkArm {
 public:
  using Scalar = Scalar_;
  static constexpr int kDof = 2;        ///< n
  static constexpr int kTaskDim = 2;    ///< m
  static constexpr int kKinParams = 2;  ///< r
  static constexpr int kDynParams = 5;  ///< p

  using JointVector = Vector<Scalar, kDof>;
  using JointMatrix = Matrix<Scalar, kDof, kDof>;
  using TaskVector = Vector<Scalar, kTaskDim>;
  using Jacobian = Matrix<Scalar, kTaskDim, kDof>;
  using KinParams = Vector<Scalar, kKinParams>;
  using DynParams = Vector<Scalar, kDynParams>;
  using KinRegressor = Matrix<Scalar, kTaskDim, kKinParams>;  ///< Y_k, (4)
  using DynRegressor = Matrix<Scalar, kDof, kDynParams>;      ///< Y_d, (8)
  using ContactRegressor = Matrix<Scalar, kDof, kKinParams>;  ///< Y_e, (9)
  using Friction = JointFriction<Scalar, kDof>;

  /// Sines and cosines of one configuration, computed once per evaluation and shared by every term.
  struct Workspace {
    Scalar s1, c1, s2, c2, s12, c12;
  };

  /// Table 1 of [AI]: link lengths [m].
  static KinParams table1_kinematics() { return KinParams(0.450, 0.450); }
  /// Table 1 of [AI]: theta_d1..3 [N m s^2/rad], theta_d4..5 [N m].
  static DynParams table1_dynamics() {
    DynParams t;
    t << 2.351, 0.084, 0.102, 38.465, 1.825;
    return t;
  }
  /// Friction of [AI] Section 5 (plant only): viscous 2.288, 0.175 N m s/rad; Coulomb 7.17 (qd1 >
  /// 0), 8.049 (qd1 < 0) and 1.734 N m.
  static Friction section5_friction() {
    return Friction(JointVector(2.288, 0.175), JointVector(7.17, 1.734), JointVector(8.049, 1.734));
  }

  /// Physical link data of the arm for engines that need bodies (MuJoCo, KDL): masses, lengths, COM
  /// distances and inertias about the COM that give Table 1's theta_d1, theta_d3, theta_d4 and
  /// theta_d5 exactly and theta_d2 = 0.083716; Table 1 is rounded, and no body model meets its
  /// theta_d2 = 0.084 and theta_d5 = 1.825 together with l1 = 0.45 m and g = 9.81.
  struct Bodies {
    Scalar m1 = Scalar(23.902), m2 = Scalar(3.880), l1 = Scalar(0.45), l2 = Scalar(0.45);
    Scalar lc1 = Scalar(0.0909965), lc2 = Scalar(0.0479471);
    Scalar I1 = Scalar(1.265383), I2 = Scalar(0.0930802), g = Scalar(9.81);
    DynParams theta_d() const { return dynamics_from_bodies(m1, m2, l1, lc1, lc2, I1, I2, g); }
  };

  /// theta_d of [AI] Section 5 from link data: masses m, lengths l1, COM distances lc, inertias
  /// about the COM I, gravity g.
  static DynParams dynamics_from_bodies(Scalar m1, Scalar m2, Scalar l1, Scalar lc1, Scalar lc2,
                                        Scalar I1, Scalar I2, Scalar g) {
    DynParams t;
    t << m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2) + I1 + I2, m2 * l1 * lc2, m2 * lc2 * lc2 + I2,
        g * (m1 * lc1 + m2 * l1), g * m2 * lc2;
    return t;
  }

  /// Throws std::invalid_argument unless the parameters describe a physical arm: positive link
  /// lengths and an inertia matrix positive definite at every q (theta_d3 > 0, theta_d3 (theta_d1 -
  /// theta_d3) > theta_d2^2, from det M = theta_d3 (theta_d1 - theta_d3) - theta_d2^2 cos^2 q2).
  static void validate(const KinParams& theta_k, const DynParams& theta_d, const char* where,
                       const char* kin_name = "theta_k", const char* dyn_name = "theta_d") {
    detail::require_positive_diagonal(where, kin_name, theta_k);
    detail::require_all_finite(where, dyn_name, theta_d);
    validate_inertia(theta_d, where, dyn_name);
  }

  static void validate_inertia(const DynParams& t, const char* where, const char* name) {
    detail::require_all_finite(where, name, t);
    if (!(t(2) > 0)) {
      detail::fail(where, ": ", name,
                   " gives an inertia matrix that is not positive definite: ", name, "3 = ", t(2),
                   " must be > 0");
    }
    const Scalar margin = t(2) * (t(0) - t(2)) - t(1) * t(1);
    if (!(margin > 0)) {
      detail::fail(where, ": ", name,
                   " gives an inertia matrix that is not positive definite at q2 = 0: ", name,
                   "3 (", name, "1 - ", name, "3) - ", name, "2^2 = ", margin, " must be > 0");
    }
  }

  /// The arm with Table 1 parameters and the Section 5 friction.
  TwoLinkArm() : TwoLinkArm(table1_kinematics(), table1_dynamics(), section5_friction()) {}

  TwoLinkArm(const KinParams& theta_k, const DynParams& theta_d, const Friction& friction)
      : theta_k_(theta_k), theta_d_(theta_d), friction_(friction) {
    validate(theta_k, theta_d, "ictl::TwoLinkArm");
  }

  const KinParams& kinematic_parameters() const { return theta_k_; }
  const DynParams& dynamic_parameters() const { return theta_d_; }
  const Friction& friction() const { return friction_; }

  static Workspace workspace(const JointVector& q) {
    const auto p = detail::angle_pair(q(0), q(1));
    return Workspace{p.sa, p.ca, p.sb, p.cb, p.sab, p.cab};
  }

  // --- Kinematics, at any kinematic parameters -------------------------------------------------

  /// Forward kinematics (1).
  static TaskVector position(const Workspace& t, const KinParams& k) {
    return TaskVector(k(0) * t.s1 + k(1) * t.s12, -k(0) * t.c1 - k(1) * t.c12);
  }

  /// Analytic Jacobian J = dK/dq of [AI] Section 5.
  static Jacobian jacobian(const Workspace& t, const KinParams& k) {
    Jacobian J;
    J << k(0) * t.c1 + k(1) * t.c12, k(1) * t.c12, k(0) * t.s1 + k(1) * t.s12, k(1) * t.s12;
    return J;
  }

  /// (dJ/dq qd) qd at fixed parameters: the velocity-product part of (3).
  static TaskVector jacobian_dot_qdot(const Workspace& t, const JointVector& qd,
                                      const KinParams& k) {
    const Scalar w1 = qd(0) * qd(0);
    const Scalar w12 = (qd(0) + qd(1)) * (qd(0) + qd(1));
    return TaskVector(-k(0) * t.s1 * w1 - k(1) * t.s12 * w12,
                      k(0) * t.c1 * w1 + k(1) * t.c12 * w12);
  }

  /// Kinematic regressor of Property 1: Y_k(q, qd) theta_k = J(q) qd.
  static KinRegressor kinematic_regressor(const Workspace& t, const JointVector& qd) {
    const Scalar w12 = qd(0) + qd(1);
    KinRegressor Y;
    Y << qd(0) * t.c1, w12 * t.c12, qd(0) * t.s1, w12 * t.s12;
    return Y;
  }

  /// Contact regressor of Property 4: Y_e(q, fe) theta_k = J^T(q) fe.
  static ContactRegressor contact_regressor(const Workspace& t, const TaskVector& fe) {
    const Scalar e11 = fe(0) * t.c1 + fe(1) * t.s1;
    const Scalar e12 = fe(0) * t.c12 + fe(1) * t.s12;
    ContactRegressor Y;
    Y << e11, e12, Scalar(0), e12;
    return Y;
  }

  // --- Dynamics, at any dynamic parameters -----------------------------------------------------

  static JointMatrix inertia(const Workspace& t, const DynParams& d) {
    JointMatrix M;
    const Scalar m12 = d(2) + d(1) * t.c2;
    M << d(0) + Scalar(2) * d(1) * t.c2, m12, m12, d(2);
    return M;
  }

  /// C(q, qd) qd with the C of [AI] Section 5 (right product, but not the Christoffel
  /// factorisation).
  static JointVector coriolis(const Workspace& t, const JointVector& qd, const DynParams& d) {
    const Scalar h = d(1) * t.s2;
    return JointVector(-h * (Scalar(2) * qd(0) + qd(1)) * qd(1), h * qd(0) * qd(0));
  }

  static JointVector gravity(const Workspace& t, const DynParams& d) {
    return JointVector(d(3) * t.s1 + d(4) * t.s12, d(4) * t.s12);
  }

  /// Potential energy U with g = dU/dq: -(theta_d4 cos q1 + theta_d5 cos(q1 + q2)) (zero at the
  /// horizontal).
  static Scalar potential_energy(const Workspace& t, const DynParams& d) {
    return -(d(3) * t.c1 + d(4) * t.c12);
  }

  /// Dynamic regressor of Property 3 as written in [AI] Section 5:
  /// Y_d(q, qd, qdd) theta_d = M(q) qdd + C(q, qd) qd + g(q).
  static DynRegressor dynamic_regressor(const Workspace& t, const JointVector& qd,
                                        const JointVector& qdd) {
    DynRegressor Y;
    const Scalar y12 =
        (Scalar(2) * qdd(0) + qdd(1)) * t.c2 - (Scalar(2) * qd(0) + qd(1)) * qd(1) * t.s2;
    const Scalar y22 = qdd(0) * t.c2 + qd(0) * qd(0) * t.s2;
    Y << qdd(0), y12, qdd(1), t.s1, t.s12, Scalar(0), y22, qdd(0) + qdd(1), Scalar(0), t.s12;
    return Y;
  }

  // --- The same functions at this arm's own (true) parameters: the plant interface -------------

  TaskVector position(const Workspace& t) const { return position(t, theta_k_); }
  Jacobian jacobian(const Workspace& t) const { return jacobian(t, theta_k_); }
  TaskVector jacobian_dot_qdot(const Workspace& t, const JointVector& qd) const {
    return jacobian_dot_qdot(t, qd, theta_k_);
  }
  JointMatrix inertia(const Workspace& t) const { return inertia(t, theta_d_); }
  JointVector coriolis(const Workspace& t, const JointVector& qd) const {
    return coriolis(t, qd, theta_d_);
  }
  JointVector gravity(const Workspace& t) const { return gravity(t, theta_d_); }
  Scalar potential_energy(const Workspace& t) const { return potential_energy(t, theta_d_); }

  /// Inverse kinematics of (1): the joint angles that put the end effector at x, on the chosen
  /// elbow branch; empty when x is out of reach.
  static std::optional<JointVector> inverse_kinematics(const TaskVector& x, const KinParams& k,
                                                       Elbow elbow) {
    const Scalar l1 = k(0);
    const Scalar l2 = k(1);
    const Scalar c2 = (x.squaredNorm() - l1 * l1 - l2 * l2) / (Scalar(2) * l1 * l2);
    if (!(c2 >= Scalar(-1) && c2 <= Scalar(1))) {
      return std::nullopt;
    }
    Scalar q2 = std::acos(c2);
    if (elbow == Elbow::negative) {
      q2 = -q2;
    }
    // Angle of x from the downward vertical, minus the angle the elbow adds.
    const Scalar q1 =
        std::atan2(x(0), -x(1)) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    return JointVector(q1, q2);
  }

 private:
  KinParams theta_k_;
  DynParams theta_d_;
  Friction friction_;
};

}  // namespace ictl
