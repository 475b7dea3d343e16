// B2: operational-space control (Khatib 1987) as robosuite ships it
// (ARISE-Initiative/robosuite robosuite/controllers/parts/arm/osc.py,
// robosuite/utils/control_utils.py, defaults controllers/config/default/parts/osc_pose.json):
//
//   F = k_p (p_d - p) - k_d v_p,   T = k_p e_o - k_d w,   e_o = 0.5 sum_i r_i x r_d,i,
//   Lambda_p = (J_p M^-1 J_p^T)^+,  Lambda_o = (J_o M^-1 J_o^T)^+,  Lambda = (J M^-1 J^T)^+,
//   tau = J^T [Lambda_p F; Lambda_o T] + C(q, qd) qd + g(q)
//         + N^T M (k_j (q_0 - q) - 2 sqrt(k_j) qd),   N = I - Jbar J,  Jbar = M^-1 J^T Lambda,
//
// the decoupled wrench of "uncouple_pos_ori", ^+ the pseudo-inverse with eigenvalues below
// 2.5e-4 dropped, the goal's velocity taken as zero (robosuite's vel_pos_error = -v). Defaults
// k_p = 150 on all six axes, k_d = 2 sqrt(k_p), k_j = 10. The controller bounds nothing; the
// robot clips, np.clip(tau, low, high) with the actuators' ranges (the clip to T here).
#pragma once

#include <cmath>
#include <limits>

#include "ictl/baselines/common.hpp"
#include "ictl/core/pose.hpp"

namespace ictl::baselines {

/// The pseudo-inverse of a symmetric positive semi-definite A with eigenvalues below `floor`
/// dropped (the eigen-decomposition of core/linalg.hpp).
template <typename Scalar, int K>
Matrix<Scalar, K, K> truncated_inverse(const Matrix<Scalar, K, K>& A, Scalar floor) noexcept {
  const auto eig = linalg::symmetric_eigen(A);
  Vector<Scalar, K> inv = Vector<Scalar, K>::Zero();
  for (int i = 0; i < K; ++i) {
    if (eig.values(i) >= floor) {
      inv(i) = Scalar(1) / eig.values(i);
    }
  }
  return eig.vectors * inv.asDiagonal() * eig.vectors.transpose();
}

template <class Model>
class OperationalSpaceControl {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = 3;
  static constexpr int kStateSize = 0;
  /// robosuite compensates gravity in its command (C qd + g): behind a robot that adds g the
  /// interface sends the command less g (ictl::RobotTorqueInterface).
  static constexpr bool kGravityByRobot = false;
  using JointVector = Vector<Scalar, N>;
  using Vec6 = Vector<Scalar, 6>;
  using State = Vector<Scalar, 0>;
  using MeasurementType = PoseMeasurement<Scalar, N>;
  using Reference = PoseReference<Scalar>;
  using Output = BaselineOutput<Scalar, N, 0>;

  /// Every field without a published value unset until given; robosuite() gives its defaults.
  struct Gains {
    Vec6 kp = Vec6::Constant(ictl::detail::unset<Scalar>());  ///< [N/m x 3; N m/rad x 3], >= 0
    Vec6 kd = Vec6::Constant(ictl::detail::unset<Scalar>());  ///< >= 0
    Scalar k_j = ictl::detail::unset<Scalar>();  ///< null-space posture stiffness [1/s^2], >= 0
    JointVector q_0 = JointVector::Constant(ictl::detail::unset<Scalar>());  ///< posture [rad]
    Scalar eigen_floor = Scalar(2.5e-4);  ///< eigenvalues of Lambda^-1 below it are dropped
    /// The robot's clip [N m], > 0 (infinity: none).
    JointVector T = JointVector::Constant(ictl::detail::unset<Scalar>());
  };

  /// osc_pose.json: k_p = 150, k_d = 2 sqrt(k_p), k_j = 10; the clip to the actuators' T.
  static Gains robosuite(const JointVector& q_0, const JointVector& T) {
    Gains g;
    g.kp.setConstant(150);
    g.kd = Scalar(2) * g.kp.cwiseSqrt();
    g.k_j = Scalar(10);
    g.q_0 = q_0;
    g.T = T;
    return g;
  }

  /// \param model the arm whose M, C qd, g and J the law uses (the robot's model)
  /// \param gains every field set (robosuite())
  /// \throws std::invalid_argument naming an unset or invalid gain
  OperationalSpaceControl(const Model& model, const Gains& gains) : model_(model), g_(gains) {
    constexpr const char* where = "ictl::baselines::OperationalSpaceControl";
    detail::require_gains(where, "kp", gains.kp);
    detail::require_gains(where, "kd", gains.kd);
    ictl::detail::require_set(where, "k_j", gains.k_j);
    ictl::detail::require_non_negative(where, "k_j", gains.k_j);
    ictl::detail::require_all_finite(where, "q_0", gains.q_0);
    ictl::detail::require_positive(where, "eigen_floor", gains.eigen_floor);
    for (int i = 0; i < N; ++i) {
      if (!(gains.T(i) > 0)) {
        ictl::detail::fail(where, ": T[", i + 1, "] = ", gains.T(i),
                           " must be > 0 (infinity: no clip)");
      }
    }
  }

  const Model& model() const { return model_; }
  const Gains& gains() const { return g_; }
  const JointVector& torque_limits() const { return g_.T; }
  State initial_state(const MeasurementType& /*m*/) const { return State(); }

  Output evaluate(const MeasurementType& m, const Reference& ref,
                  const State& /*s*/) const noexcept {
    Output out;
    const auto ws = model_.workspace(m.q);
    const Matrix<Scalar, 6, N> J = pose_jacobian(model_, ws);
    const Matrix<Scalar, N, N> Mq = model_.inertia(ws);
    const Matrix<Scalar, N, N> Minv = linalg::inverse_symmetric(Mq);
    const Matrix<Scalar, 3, 3> R_d = ref.q_d.normalized().toRotationMatrix();
    out.e.template head<3>() = ref.x - model_.position(ws);
    out.e.template tail<3>() = robosuite_orientation_error(R_d, model_.orientation(ws));
    const Vec6 v = J * m.qd;
    const Vec6 F = g_.kp.cwiseProduct(out.e) - g_.kd.cwiseProduct(v);
    const Matrix<Scalar, 6, 6> Linv = J * Minv * J.transpose();
    const Matrix<Scalar, 3, 3> Lp_inv = Linv.template topLeftCorner<3, 3>();
    const Matrix<Scalar, 3, 3> Lo_inv = Linv.template bottomRightCorner<3, 3>();
    Vec6 wrench;
    wrench.template head<3>() = truncated_inverse(Lp_inv, g_.eigen_floor) * F.template head<3>();
    wrench.template tail<3>() = truncated_inverse(Lo_inv, g_.eigen_floor) * F.template tail<3>();
    const Matrix<Scalar, 6, 6> Lambda = truncated_inverse(Linv, g_.eigen_floor);
    const Matrix<Scalar, N, 6> Jbar = Minv * J.transpose() * Lambda;
    const Matrix<Scalar, N, N> Nmat = Matrix<Scalar, N, N>::Identity() - Jbar * J;
    const JointVector posture =
        Mq * (g_.k_j * (g_.q_0 - m.q) - Scalar(2) * std::sqrt(g_.k_j) * m.qd);
    out.u_law = J.transpose() * wrench + model_.coriolis(ws, m.qd) + model_.gravity(ws) +
                Nmat.transpose() * posture;
    if (!ictl::detail::all_finite(out.u_law)) {
      const JointVector g = model_.gravity(ws);  // stateless: gravity compensation alone
      out.u = ictl::detail::all_finite(g) ? JointVector(g.cwiseMax(-g_.T).cwiseMin(g_.T))
                                          : JointVector::Zero();
      out.status = ControlStatus::non_finite;
      return out;
    }
    out.u = out.u_law.cwiseMax(-g_.T).cwiseMin(g_.T);
    return out;
  }

  template <class Row>
  void record(const Output& out, const State& /*s*/, Row& row) const {
    row.add("u_law", out.u_law);
    row.add("e_pose", out.e);
  }

 private:
  Model model_;
  Gains g_;
};

}  // namespace ictl::baselines
