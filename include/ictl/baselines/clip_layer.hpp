// B4: a Cartesian impedance behind clip-based safety layers, as CRISP configures it
// (utiasDSL/crisp_controllers src/cartesian_controller.yaml; ros2_control on Franka, Kinova, iiwa):
//
//   e = clip([p - p_d; -e(R_d, R)], +-0.1 m, +-0.5 rad)   (per component),
//   tau = J^T (-K e - D v) + (I - J^T J^T#) (k_n (q_n - q) - 2 sqrt(k_n) qd) + tau_lim + C qd,
//   tau_lim,i = 5 N m (1 - d_i / 0.1 rad) away from a joint limit within d_i < 0.1 rad of it,
//
// then the rate clamp (0.5 N m per tick from the last command) and the torque clip to T
// (`limit_torques`). K_pos = 500 N/m, K_rot = 30 N m/rad, D = 2 sqrt(K), k_n = 1; e(R_d, R) is the
// library's rotation vector (core/rotation.hpp), J^T# Franka's damped pseudo-inverse (lambda 0.2).
// The repulsion's shape within the band (a linear ramp to 5 N m, continuous) is this library's
// choice: the configuration gives the torque and the band only. Gravity by the robot.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ictl/baselines/common.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/core/rotation.hpp"

namespace ictl::baselines {

template <class Model>
class ClipLayer {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = 3;
  static constexpr int kStateSize = N;  ///< the last command sent
  static constexpr bool kGravityByRobot = true;
  using JointVector = Vector<Scalar, N>;
  using Vec6 = Vector<Scalar, 6>;
  using State = Vector<Scalar, N>;
  using MeasurementType = PoseMeasurement<Scalar, N>;
  using Reference = PoseReference<Scalar>;
  using Output = BaselineOutput<Scalar, N, N>;

  struct Gains {
    Vec6 K = Vec6::Constant(ictl::detail::unset<Scalar>());      ///< >= 0
    Vec6 D = Vec6::Constant(ictl::detail::unset<Scalar>());      ///< >= 0
    Scalar error_clip_position = ictl::detail::unset<Scalar>();  ///< > 0 [m]
    Scalar error_clip_rotation = ictl::detail::unset<Scalar>();  ///< > 0 [rad]
    Scalar k_n = ictl::detail::unset<Scalar>();                  ///< >= 0 [N m/rad]
    JointVector q_n = JointVector::Constant(ictl::detail::unset<Scalar>());
    Scalar lambda = ictl::detail::unset<Scalar>();        ///< > 0
    Scalar limit_torque = ictl::detail::unset<Scalar>();  ///< repulsion at a limit [N m], >= 0
    Scalar limit_band = ictl::detail::unset<Scalar>();    ///< > 0 [rad]
    Scalar max_step = ictl::detail::unset<Scalar>();      ///< per tick [N m], > 0
    JointVector T = JointVector::Constant(ictl::detail::unset<Scalar>());  ///< > 0 [N m]
  };

  /// cartesian_controller.yaml: K_pos 500, K_rot 30, D = 2 sqrt(K), the error clip 0.1 m / 0.5
  /// rad, k_n = 1, the repulsion 5 N m within 0.1 rad, 0.5 N m per tick, the clip to T.
  static Gains crisp(const JointVector& q_n, const JointVector& T) {
    Gains g;
    g.K << 500, 500, 500, 30, 30, 30;
    g.D = Scalar(2) * g.K.cwiseSqrt();
    g.error_clip_position = Scalar(0.1);
    g.error_clip_rotation = Scalar(0.5);
    g.k_n = Scalar(1);
    g.q_n = q_n;
    g.lambda = Scalar(0.2);
    g.limit_torque = Scalar(5);
    g.limit_band = Scalar(0.1);
    g.max_step = Scalar(0.5);
    g.T = T;
    return g;
  }

  /// \param model  the arm (its J, R, C qd and joint limits)
  /// \param gains  every field set (crisp())
  /// \param period the tick evaluate() describes [s]
  /// \throws std::invalid_argument naming an unset or invalid gain
  ClipLayer(const Model& model, const Gains& gains, Scalar period = Scalar(1e-3))
      : model_(model), g_(gains), period_(period) {
    constexpr const char* where = "ictl::baselines::ClipLayer";
    detail::require_gains(where, "K", gains.K);
    detail::require_gains(where, "D", gains.D);
    ictl::detail::require_set(where, "error_clip_position", gains.error_clip_position);
    ictl::detail::require_positive(where, "error_clip_position", gains.error_clip_position);
    ictl::detail::require_set(where, "error_clip_rotation", gains.error_clip_rotation);
    ictl::detail::require_positive(where, "error_clip_rotation", gains.error_clip_rotation);
    ictl::detail::require_set(where, "k_n", gains.k_n);
    ictl::detail::require_non_negative(where, "k_n", gains.k_n);
    ictl::detail::require_all_finite(where, "q_n", gains.q_n);
    ictl::detail::require_set(where, "lambda", gains.lambda);
    ictl::detail::require_positive(where, "lambda", gains.lambda);
    ictl::detail::require_set(where, "limit_torque", gains.limit_torque);
    ictl::detail::require_non_negative(where, "limit_torque", gains.limit_torque);
    ictl::detail::require_set(where, "limit_band", gains.limit_band);
    ictl::detail::require_positive(where, "limit_band", gains.limit_band);
    detail::require_step(where, "max_step", gains.max_step);
    ictl::detail::require_positive_diagonal(where, "T", gains.T);
    ictl::detail::require_all_finite(where, "T", gains.T);
    if (!valid_period(period)) {
      ictl::detail::fail(where, ": period = ", period, " must lie in (0, ",
                         longest_period<Scalar>(), "] s");
    }
  }

  const Model& model() const { return model_; }
  const Gains& gains() const { return g_; }
  const JointVector& torque_limits() const { return g_.T; }
  State initial_state(const MeasurementType& /*m*/) const { return State::Zero(); }

  /// The repulsion from the joint limits at q (zero outside the band, limit_torque at a limit).
  JointVector limit_repulsion(const JointVector& q) const noexcept {
    JointVector tau = JointVector::Zero();
    const JointVector& lo = model_.lower_limits();
    const JointVector& hi = model_.upper_limits();
    for (int i = 0; i < N; ++i) {
      const Scalar d_lo = q(i) - lo(i), d_hi = hi(i) - q(i);
      if (d_lo < g_.limit_band) {
        tau(i) += g_.limit_torque * std::min(Scalar(1), Scalar(1) - d_lo / g_.limit_band);
      }
      if (d_hi < g_.limit_band) {
        tau(i) -= g_.limit_torque * std::min(Scalar(1), Scalar(1) - d_hi / g_.limit_band);
      }
    }
    return tau;
  }

  Output tick(const MeasurementType& m, const Reference& ref, State& s,
              Scalar /*dt*/) const noexcept {
    Output out;
    const JointVector last = s;
    const auto ws = model_.workspace(m.q);
    const Matrix<Scalar, 6, N> J = pose_jacobian(model_, ws);
    const Scalar cp = g_.error_clip_position, cr = g_.error_clip_rotation;
    out.e.template head<3>() = (model_.position(ws) - ref.x).cwiseMax(-cp).cwiseMin(cp);
    out.e.template tail<3>() =
        (-orientation_error(ref.q_d, Eigen::Quaternion<Scalar>(model_.orientation(ws))))
            .cwiseMax(-cr)
            .cwiseMin(cr);
    const Vec6 v = J * m.qd;
    const JointVector posture = g_.k_n * (g_.q_n - m.q) - Scalar(2) * std::sqrt(g_.k_n) * m.qd;
    out.u_law = J.transpose() * (-g_.K.cwiseProduct(out.e) - g_.D.cwiseProduct(v)) +
                damped_null_projector(J, g_.lambda) * posture + limit_repulsion(m.q) +
                model_.coriolis(ws, m.qd);
    if (!ictl::detail::all_finite(out.u_law)) {
      detail::hold_last(out, last);
      return out;
    }
    out.u = clamp_and_clip(out.u_law, last, g_.max_step, g_.T);
    s = out.u;
    out.state_dot = (out.u - last) / period_;
    return out;
  }

  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    return tick_on_copy(*this, m, ref, s, period_);
  }

  template <class Row>
  void record(const Output& out, const State& /*s*/, Row& row) const {
    row.add("u_law", out.u_law);
    row.add("e_pose", out.e);
  }

 private:
  Model model_;
  Gains g_;
  Scalar period_;
};

}  // namespace ictl::baselines
