// B1: Franka's Cartesian impedance example, the controller most Panda and FR3 users run first
// (frankaemika/franka_ros
// franka_example_controllers/src/cartesian_impedance_example_controller.cpp, 0.10.2;
// frankarobotics/franka_ros2 fr3 cartesian_impedance_example_controller.cpp, v3.4.0; libfranka
// examples/cartesian_impedance_control.cpp, 0.15.0):
//
//   tau = J^T (-K e - D v) + (I - J^T J^T#) (k_n (q_n - q) - 2 sqrt(k_n) qd) + C(q, qd) qd,
//   e = [p - p_d; e_o],  e_o = -R vec(q^-1 q_d)  (q flipped when q_d . q < 0),  v = J qd,
//
// with J the 6 x n geometric Jacobian of the tool point, J^T# the damped pseudo-inverse of J^T
// (lambda = 0.2), q_n the posture held in the null space and D = 2 sqrt(K) per axis in the
// published gains. No g(q): the robot adds gravity itself. franka_ros then moves the command at
// most delta_tau_max = 1 N m per tick from the last one (saturateTorqueRate) and franka_hw clamps
// it to the effort limits; franka_ros2 and libfranka do neither (the robot's limitRate does the
// rate). franka_ros also low-passes its target, x_d <- a x_target + (1 - a) x_d with a = 0.005 per
// tick (q_d by slerp), after computing the tick's torque.
//
// Nothing bounds the law itself: the bounds on the command are the clamp and the clip after it.
#pragma once

#include <cmath>
#include <limits>

#include "ictl/baselines/common.hpp"
#include "ictl/core/pose.hpp"

namespace ictl::baselines {

template <class Model>
class FrankaCartesianImpedance {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = 3;
  /// The last command sent (N), the filtered target position (3) and orientation (x, y, z, w).
  static constexpr int kStateSize = N + 7;
  /// The command excludes g(q): the robot adds it (ictl::RobotTorqueInterface).
  static constexpr bool kGravityByRobot = true;
  using JointVector = Vector<Scalar, N>;
  using Vec6 = Vector<Scalar, 6>;
  using State = Vector<Scalar, kStateSize>;
  using MeasurementType = PoseMeasurement<Scalar, N>;
  using Reference = PoseReference<Scalar>;
  using Output = BaselineOutput<Scalar, N, kStateSize>;

  /// Every field unset until given; franka_ros() and franka_ros2() give the published ones.
  struct Gains {
    Vec6 K = Vec6::Constant(ictl::detail::unset<Scalar>());  ///< [N/m x 3; N m/rad x 3], >= 0
    Vec6 D = Vec6::Constant(ictl::detail::unset<Scalar>());  ///< [N s/m x 3; N m s/rad x 3], >= 0
    Scalar k_n = ictl::detail::unset<Scalar>();              ///< null-space stiffness [N m/rad]
    JointVector q_n = JointVector::Constant(ictl::detail::unset<Scalar>());  ///< posture [rad]
    Scalar lambda = ictl::detail::unset<Scalar>();         ///< damping of J^T# (0.2), > 0
    Scalar delta_tau_max = ictl::detail::unset<Scalar>();  ///< per tick [N m]; inf: no clamp
    Scalar target_filter = ictl::detail::unset<Scalar>();  ///< a in (0, 1]; 1: no filter
    /// The effort clamp of the command [N m], > 0; infinity: none.
    JointVector T = JointVector::Constant(ictl::detail::unset<Scalar>());
  };

  /// franka_ros 0.10.2: K_t = 200 N/m, K_r = 10 N m/rad, D = 2 sqrt(K), k_n = 0.5, 1 N m per
  /// tick, the target filter a = 0.005, the effort clamp T.
  static Gains franka_ros(const JointVector& q_n, const JointVector& T) {
    Gains g;
    g.K << 200, 200, 200, 10, 10, 10;
    g.D = Scalar(2) * g.K.cwiseSqrt();
    g.k_n = Scalar(0.5);
    g.q_n = q_n;
    g.lambda = Scalar(0.2);
    g.delta_tau_max = Scalar(1);
    g.target_filter = Scalar(0.005);
    g.T = T;
    return g;
  }
  /// franka_ros2 v3.4.0 (and libfranka's example): K_t = 150, K_r = 10, k_n = 20, no rate clamp,
  /// no target filter, no clamp of the magnitude.
  static Gains franka_ros2(const JointVector& q_n) {
    Gains g;
    g.K << 150, 150, 150, 10, 10, 10;
    g.D = Scalar(2) * g.K.cwiseSqrt();
    g.k_n = Scalar(20);
    g.q_n = q_n;
    g.lambda = Scalar(0.2);
    g.delta_tau_max = std::numeric_limits<Scalar>::infinity();
    g.target_filter = Scalar(1);
    g.T.setConstant(std::numeric_limits<Scalar>::infinity());
    return g;
  }

  /// \param model  the arm the controller's J, R and C qd come from (the robot's model)
  /// \param gains  every field set (franka_ros() or franka_ros2())
  /// \param period the tick evaluate() describes [s] (the Panda's 1 ms)
  /// \throws std::invalid_argument naming an unset or invalid gain
  FrankaCartesianImpedance(const Model& model, const Gains& gains, Scalar period = Scalar(1e-3))
      : model_(model), g_(gains), period_(period) {
    constexpr const char* where = "ictl::baselines::FrankaCartesianImpedance";
    detail::require_gains(where, "K", gains.K);
    detail::require_gains(where, "D", gains.D);
    ictl::detail::require_set(where, "k_n", gains.k_n);
    ictl::detail::require_non_negative(where, "k_n", gains.k_n);
    ictl::detail::require_all_finite(where, "q_n", gains.q_n);
    ictl::detail::require_set(where, "lambda", gains.lambda);
    ictl::detail::require_positive(where, "lambda", gains.lambda);
    detail::require_step(where, "delta_tau_max", gains.delta_tau_max);
    if (!(gains.target_filter > 0 && gains.target_filter <= 1)) {
      ictl::detail::fail(where, ": target_filter = ", gains.target_filter, " must lie in (0, 1]");
    }
    for (int i = 0; i < N; ++i) {
      if (!(gains.T(i) > 0)) {
        ictl::detail::fail(where, ": T[", i + 1, "] = ", gains.T(i),
                           " must be > 0 (infinity: no clamp)");
      }
    }
    if (!valid_period(period)) {
      ictl::detail::fail(where, ": period = ", period, " must lie in (0, ",
                         longest_period<Scalar>(), "] s");
    }
  }

  const Model& model() const { return model_; }
  const Gains& gains() const { return g_; }
  /// The effort clamp (infinite when there is none).
  const JointVector& torque_limits() const { return g_.T; }

  /// No command sent yet; the target filter starts at the measured pose (franka_ros starting()).
  State initial_state(const MeasurementType& m) const {
    const auto ws = model_.workspace(m.q);
    State s;
    s.template head<N>().setZero();
    s.template segment<3>(N) = model_.position(ws);
    s.template tail<4>() = Eigen::Quaternion<Scalar>(model_.orientation(ws)).coeffs();
    return s;
  }

  /// One tick: the law at the filtered target, the rate clamp from the last command, the effort
  /// clamp; then the target filter advances. A non-finite command holds the last one.
  Output tick(const MeasurementType& m, const Reference& ref, State& s,
              Scalar /*dt*/) const noexcept {
    Output out;
    const auto ws = model_.workspace(m.q);
    const JointVector last = s.template head<N>();
    const Vector<Scalar, 3> x_f = s.template segment<3>(N);
    Eigen::Quaternion<Scalar> q_f;
    q_f.coeffs() = s.template tail<4>();
    const Matrix<Scalar, 6, N> J = pose_jacobian(model_, ws);
    out.e.template head<3>() = model_.position(ws) - x_f;
    out.e.template tail<3>() = franka_orientation_error(q_f, model_.orientation(ws));
    const Vec6 v = J * m.qd;
    const JointVector posture = g_.k_n * (g_.q_n - m.q) - Scalar(2) * std::sqrt(g_.k_n) * m.qd;
    out.u_law = J.transpose() * (-g_.K.cwiseProduct(out.e) - g_.D.cwiseProduct(v)) +
                damped_null_projector(J, g_.lambda) * posture + model_.coriolis(ws, m.qd);
    if (!ictl::detail::all_finite(out.u_law)) {
      detail::hold_last(out, last);
      return out;
    }
    out.u = clamp_and_clip(out.u_law, last, g_.delta_tau_max, g_.T);
    const State before = s;
    s.template head<N>() = out.u;
    const Scalar a = g_.target_filter;
    s.template segment<3>(N) = a * ref.x + (Scalar(1) - a) * x_f;
    s.template tail<4>() = q_f.slerp(a, ref.q_d.normalized()).coeffs();
    out.state_dot = (s - before) / period_;
    return out;
  }

  /// A tick of the nominal period on an unchanged state.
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
