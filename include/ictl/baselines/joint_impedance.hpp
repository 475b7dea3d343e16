// B3: libfranka's joint impedance example (libfranka examples/joint_impedance_control.cpp,
// 0.15.0), a PD on the joints with the Coriolis term, gravity by the robot:
//
//   tau = K (q_d - q) - D qd + C(q, qd) qd,
//
// K = (600, 600, 600, 600, 250, 150, 50) N m/rad, D = (50, 50, 50, 50, 30, 25, 15) N m s/rad, q_d
// from the robot's inverse kinematics of a Cartesian motion (the damping acts on qd, not on
// qd - qd_d), the output through franka::limitRate(kMaxTorqueRate, tau, tau_J_d): at most
// (1000 - 1e-3) N m/s x 1 ms from the last command per tick. Nothing bounds the magnitude.
// franka_ros2's version: K = (24, 24, 24, 24, 10, 6, 2), D = (2, 2, 2, 1, 1, 1, 0.5), no C qd.
#pragma once

#include <cmath>
#include <limits>

#include "ictl/baselines/common.hpp"
#include "ictl/core/pose.hpp"

namespace ictl::baselines {

/// A joint-space reference: the desired joint positions and velocities (qd_d is not used by
/// JointImpedance; it is there for the logs and for laws that track it).
template <typename Scalar, int N>
struct JointReference {
  Vector<Scalar, N> q_d = Vector<Scalar, N>::Zero();
  Vector<Scalar, N> qd_d = Vector<Scalar, N>::Zero();
};

template <class Model>
class JointImpedance {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = 3;
  static constexpr int kStateSize = N;  ///< the last command sent
  static constexpr bool kGravityByRobot = true;
  using JointVector = Vector<Scalar, N>;
  using State = Vector<Scalar, N>;
  using MeasurementType = PoseMeasurement<Scalar, N>;
  using Reference = JointReference<Scalar, N>;
  using Output = BaselineOutput<Scalar, N, N>;

  struct Gains {
    JointVector K = JointVector::Constant(ictl::detail::unset<Scalar>());  ///< >= 0 [N m/rad]
    JointVector D = JointVector::Constant(ictl::detail::unset<Scalar>());  ///< >= 0 [N m s/rad]
    bool coriolis = true;  ///< add C qd (libfranka's example does, franka_ros2's does not)
    /// limitRate's bound per tick [N m], > 0 (infinity: no limit).
    Scalar max_step = ictl::detail::unset<Scalar>();
  };

  /// libfranka 0.15.0's example (a 7-joint arm): its K, D, C qd, limitRate at 1000 N m/s.
  static Gains libfranka() {
    static_assert(N == 7, "libfranka's gains are the Panda's seven joints");
    Gains g;
    g.K << 600, 600, 600, 600, 250, 150, 50;
    g.D << 50, 50, 50, 50, 30, 25, 15;
    g.max_step = (Scalar(1000) - Scalar(1e-3)) * Scalar(1e-3);
    return g;
  }

  /// \param model  the arm (its C qd)
  /// \param gains  every field set (libfranka())
  /// \param period the tick evaluate() describes [s]
  /// \throws std::invalid_argument naming an unset or invalid gain
  JointImpedance(const Model& model, const Gains& gains, Scalar period = Scalar(1e-3))
      : model_(model), g_(gains), period_(period) {
    constexpr const char* where = "ictl::baselines::JointImpedance";
    detail::require_gains(where, "K", gains.K);
    detail::require_gains(where, "D", gains.D);
    detail::require_step(where, "max_step", gains.max_step);
    if (!valid_period(period)) {
      ictl::detail::fail(where, ": period = ", period, " must lie in (0, ",
                         longest_period<Scalar>(), "] s");
    }
  }

  const Model& model() const { return model_; }
  const Gains& gains() const { return g_; }
  /// None: the example does not bound the magnitude.
  JointVector torque_limits() const {
    return JointVector::Constant(std::numeric_limits<Scalar>::infinity());
  }
  State initial_state(const MeasurementType& /*m*/) const { return State::Zero(); }

  Output tick(const MeasurementType& m, const Reference& ref, State& s,
              Scalar /*dt*/) const noexcept {
    Output out;
    const JointVector last = s;
    out.e.setZero();
    out.u_law = g_.K.cwiseProduct(ref.q_d - m.q) - g_.D.cwiseProduct(m.qd);
    if (g_.coriolis) {
      out.u_law += model_.coriolis(model_.workspace(m.q), m.qd);
    }
    if (!ictl::detail::all_finite(out.u_law)) {
      detail::hold_last(out, last);
      return out;
    }
    out.u = clamp_step<Scalar, N>(out.u_law, last, JointVector::Constant(g_.max_step));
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
  }

 private:
  Model model_;
  Gains g_;
  Scalar period_;
};

}  // namespace ictl::baselines
