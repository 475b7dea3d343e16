// A plant, a controller with its own state, an environment and a reference, closed into one ODE
// over the packed state X = [q; qd; controller state]. One integrator advances all of it, so every
// RK4 stage sees a consistent plant/controller pair. Knows nothing about any particular paper.
#pragma once

#include <limits>
#include <string>
#include <type_traits>

#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/io/record.hpp"
#include "ictl/sim/forward_dynamics.hpp"

namespace ictl {

namespace detail {
template <class S, class = void>
struct has_component_names : std::false_type {};
template <class S>
struct has_component_names<S, std::void_t<decltype(S::name(0))>> : std::true_type {};

// The controller's reading and reference types (a pose law's carry the rotational half), or the
// position task's for a controller that does not name them.
template <class C, class Default, class = void>
struct measurement_of {
  using type = Default;
};
template <class C, class Default>
struct measurement_of<C, Default, std::void_t<typename C::MeasurementType>> {
  using type = typename C::MeasurementType;
};
template <class C, class Default, class = void>
struct reference_of {
  using type = Default;
};
template <class C, class Default>
struct reference_of<C, Default, std::void_t<typename C::Reference>> {
  using type = typename C::Reference;
};
}  // namespace detail

template <class Model, class Controller, class Environment, class Trajectory>
class ClosedLoop {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = Model::kTaskDim;
  static constexpr int NC = Controller::kStateSize;
  static constexpr int kStateSize = 2 * N + NC;

  using JointVector = Vector<Scalar, N>;
  using TaskVector = Vector<Scalar, M>;
  using State = Vector<Scalar, kStateSize>;
  using ControllerState = typename Controller::State;
  using ControllerOutput = typename Controller::Output;
  /// The controller's (a pose law's reading has the contact moment m_e: zero here, the
  /// environments' contacts act at the tool point).
  using MeasurementType =
      typename detail::measurement_of<Controller, Measurement<Scalar, N, M>>::type;
  using Reference = typename detail::reference_of<Controller, TaskReference<Scalar, M>>::type;

  struct Options {
    /// Actuator limits T_i: tau_i = T_i sat(u_i / T_i). Infinite (the default) means no clipping.
    JointVector torque_limit = JointVector::Constant(std::numeric_limits<Scalar>::infinity());
    /// Feed the plant's true qdd to the controller, as the stability proofs assume. The command
    /// must then be affine in qdd; the loop solves the algebraic loop this closes. Needs a plant
    /// without Coulomb friction and without torque limits.
    bool measured_acceleration = false;
  };

  /// Every signal of the loop at one instant, computed once and shared by derivative() and logging.
  struct Signals {
    Scalar t{};
    MeasurementType measurement;  ///< what the controller saw (q, qd, x, f_e[, qdd])
    Reference reference;
    ControllerState controller_state;
    ControllerOutput output;  ///< the controller's evaluation, output.u the command
    JointVector tau;          ///< torque after the actuator limits
    JointVector qdd;          ///< plant acceleration
    TaskVector xdot;          ///< end-effector velocity J qd
  };

  ClosedLoop(const Model& plant, const Controller& controller, const Environment& environment,
             const Trajectory& trajectory, const Options& options = Options())
      : plant_(plant),
        controller_(controller),
        environment_(environment),
        trajectory_(trajectory),
        options_(options) {
    constexpr const char* where = "ictl::ClosedLoop";
    for (int i = 0; i < N; ++i) {
      if (std::isnan(options_.torque_limit(i)) || !(options_.torque_limit(i) > 0)) {
        detail::fail(where, ": torque_limit[", i + 1, "] = ", options_.torque_limit(i),
                     " must be > 0 (infinity for none)");
      }
    }
    if (options_.measured_acceleration) {
      if (plant_.friction().has_coulomb()) {
        detail::fail(where, ": measured_acceleration needs a plant without Coulomb friction");
      }
      if (options_.torque_limit.allFinite()) {
        detail::fail(where, ": measured_acceleration needs infinite torque limits");
      }
    }
  }

  const Model& plant() const { return plant_; }
  const Controller& controller() const { return controller_; }
  const Environment& environment() const { return environment_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const Options& options() const { return options_; }

  /// Name of component i of the packed state, for error messages: q1.., dq1.., then the
  /// controller's state.
  std::string state_name(int i) const {
    if (i < N) {
      return "q" + std::to_string(i + 1);
    }
    if (i < 2 * N) {
      return "dq" + std::to_string(i - N + 1);
    }
    if constexpr (detail::has_component_names<ControllerState>::value) {
      return ControllerState::name(i - 2 * N);
    }
    return "controller state " + std::to_string(i - 2 * N);
  }

  /// Applies the controller's constraint on its state (if it has one) to the packed state; simulate
  /// calls it after every step.
  void constrain(State& X) const {
    if constexpr (detail::has_constrain<Controller, ControllerState>::value) {
      ControllerState c = X.template tail<NC>();
      controller_.constrain(c);
      X.template tail<NC>() = c;
    }
  }

  /// Packed state at t = 0 from the plant's initial joint state; the controller starts from its
  /// own initial state for the first measurement.
  State initial_state(const JointVector& q0, const JointVector& qd0) const {
    State X;
    X.template head<N>() = q0;
    X.template segment<N>(N) = qd0;
    X.template tail<NC>() = controller_.initial_state(measure(q0, qd0));
    return X;
  }

  /// What the controller reads at plant state (q, qd): joint state, end-effector position, contact
  /// force.
  MeasurementType measure(const JointVector& q, const JointVector& qd) const {
    MeasurementType m;
    m.q = q;
    m.qd = qd;
    const auto ws = plant_.workspace(q);
    m.x = plant_.position(ws);
    m.fe = environment_.force(m.x, plant_.jacobian(ws) * qd);
    return m;
  }

  /// Plant acceleration under the applied torque tau (after the limits), with the contact force.
  JointVector plant_acceleration(const JointVector& q, const JointVector& qd,
                                 const JointVector& tau) const {
    const auto ws = plant_.workspace(q);
    const TaskVector x = plant_.position(ws);
    const TaskVector fe = environment_.force(x, plant_.jacobian(ws) * qd);
    return forward_dynamics(plant_, ws, qd, tau, fe);
  }

  /// The actuator limits (2): tau_i = T_i sat(u_i / T_i).
  JointVector saturate(const JointVector& u) const {
    return u.cwiseMax(-options_.torque_limit).cwiseMin(options_.torque_limit);
  }

  Signals signals(Scalar t, const State& X) const {
    Signals s;
    s.t = t;
    MeasurementType& m = s.measurement;
    m.q = X.template head<N>();
    m.qd = X.template segment<N>(N);
    s.controller_state = X.template tail<NC>();
    const auto ws = plant_.workspace(m.q);
    const auto J = plant_.jacobian(ws);
    m.x = plant_.position(ws);
    s.xdot = J * m.qd;
    m.fe = environment_.force(m.x, s.xdot);
    s.reference = trajectory_.at(t);

    if (!options_.measured_acceleration) {
      s.output = controller_.evaluate(m, s.reference, s.controller_state);
      s.tau = saturate(s.output.u);
      s.qdd = forward_dynamics(plant_, ws, m.qd, s.tau, m.fe);
      return s;
    }

    // u(qdd) = u0 + D qdd; solve M qdd + h = u(qdd) for the plant's qdd.
    m.qdd.setZero();
    const JointVector u0 = controller_.evaluate(m, s.reference, s.controller_state).u;
    Matrix<Scalar, N, N> D;
    for (int i = 0; i < N; ++i) {
      m.qdd = JointVector::Unit(i);
      D.col(i) = controller_.evaluate(m, s.reference, s.controller_state).u - u0;
    }
    const JointVector h = plant_.coriolis(ws, m.qd) + plant_.gravity(ws) + J.transpose() * m.fe +
                          plant_.friction().viscous().cwiseProduct(m.qd) +
                          plant_.friction().smooth_torque(m.qd);
    m.qdd = linalg::solve(Matrix<Scalar, N, N>(plant_.inertia(ws) - D), u0 - h);
    s.output = controller_.evaluate(m, s.reference, s.controller_state);
    s.tau = s.output.u;
    s.qdd = m.qdd;
    return s;
  }

  State derivative(Scalar t, const State& X) const {
    const Signals s = signals(t, X);
    State dX;
    dX.template head<N>() = s.measurement.qd;
    dX.template segment<N>(N) = s.qdd;
    dX.template tail<NC>() = s.output.state_dot;
    return dX;
  }

  /// The columns of the output contract at s, then the controller's own.
  template <class Row>
  void record(const Signals& s, Row& row) const {
    record_columns(row, s.t, s.measurement, s.reference, s.output, s.tau, controller_,
                   s.controller_state);
  }

 private:
  Model plant_;
  Controller controller_;
  Environment environment_;
  Trajectory trajectory_;
  Options options_;
};

}  // namespace ictl
