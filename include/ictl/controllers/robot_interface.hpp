// The torque interface of a Franka robot between any controller and the plant (libfranka 0.15,
// Robot::control with a torque callback; docs/comparison.md): the robot receives a joint torque
// without gravity, tau_c, and applies
//
//   tau_J_d = limitRate(lowpass(tau_c)),   tau = g_r(q) + tau_J_d,
//
// lowpass(tau_c) = tau_last + a (tau_c - tau_last), a = dt / (dt + 1 / (2 pi f_c)) (about 0.386 at
// the default 100 Hz; off for f_c >= 1000 Hz), limitRate clamping (tau - tau_last) / dt to
// +-(r - 1e-3) per joint (r = 1000 N m/s; when asked), dt = 1 ms and tau_last the last tau_J_d;
// g_r the robot's own gravity model. The interface takes a controller whose command excludes
// gravity (kGravityByRobot, Franka's examples); one whose command includes it (the library's laws,
// robosuite's OSC) it wraps in GravityByRobot, which sends u - g_r(q).
//
// What would stop a real robot is counted, not enforced (the run goes on, so a comparison sees
// how often): a command rate |tau_c - tau_c,last| / dt beyond r before any limiter
// (controller_torque_discontinuity), a total |g_r + tau_J_d| beyond the joint's T_i
// (tau_J_range_violation; 87 / 12 N m on a Panda), and a non-finite command (libfranka refuses
// it, the robot holds tau_last here).
//
// The bound of the library's laws on such a robot (docs/theory.md, "Behind a robot that adds
// gravity"): a stiffness law designed against T_i with g(q) in its budget (B_gi, [SS] (22))
// commands |u_i - g_i(q)| <= T_i - B_gi; RateLimited (on the command without gravity), the
// robot's low-pass and limitRate each move their output between their last one and their input,
// so |tau_J_d,i| <= T_i - B_gi by induction from 0, and with g_r = g the total stays within T_i.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "ictl/controllers/fixed_period.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// A controller whose command includes gravity, as a robot that adds g_r(q) itself takes it: the
/// command less g_r at the reading's q (and the law's own command, u_law, likewise).
template <class Controller, class RobotModel>
class GravityByRobot {
 public:
  using Scalar = typename Controller::Scalar;
  static constexpr int N = Controller::N;
  static constexpr int M = Controller::M;
  static constexpr int kStateSize = Controller::kStateSize;
  static constexpr bool kGravityByRobot = true;
  using JointVector = Vector<Scalar, N>;
  using MeasurementType = typename Controller::MeasurementType;
  using Reference = typename Controller::Reference;
  using State = typename Controller::State;
  struct Output : Controller::Output {
    JointVector u_law = JointVector::Zero();  ///< the law's command before its clip, less g_r
    JointVector robot_gravity = JointVector::Zero();  ///< g_r(q), subtracted
  };

  /// \param controller the law (its command includes g(q))
  /// \param robot      the robot's model, whose gravity(ws) the robot adds
  GravityByRobot(const Controller& controller, const RobotModel& robot)
      : inner_(controller), robot_(robot) {}

  const Controller& controller() const { return inner_; }
  /// The limits of the law's total command (what the motors see once the robot adds g_r).
  decltype(auto) torque_limits() const { return inner_.torque_limits(); }
  State initial_state(const MeasurementType& m) const { return inner_.initial_state(m); }

  Output tick(const MeasurementType& m, const Reference& ref, State& s, Scalar dt) const noexcept {
    return without_gravity(m, step(inner_, m, ref, s, dt));
  }
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    return without_gravity(m, inner_.evaluate(m, ref, s));
  }
  void constrain(State& s) const noexcept {
    if constexpr (detail::has_constrain<Controller, State>::value) {
      inner_.constrain(s);
    }
  }
  template <class Row>
  void record(const Output& out, const State& s, Row& row) const {
    inner_.record(out, s, row);
  }

 private:
  Output without_gravity(const MeasurementType& m,
                         const typename Controller::Output& law) const noexcept {
    Output out;
    static_cast<typename Controller::Output&>(out) = law;
    out.robot_gravity = robot_.gravity(robot_.workspace(m.q));
    out.u_law = detail::law_command(law) - out.robot_gravity;
    out.u = law.u - out.robot_gravity;
    return out;
  }

  Controller inner_;
  RobotModel robot_;
};

namespace detail {

/// The robot's gravity a GravityByRobot inside a controller already evaluated at this reading.
template <class T, class = void>
struct has_robot_gravity : std::false_type {};
template <class T>
struct has_robot_gravity<T, std::void_t<decltype(std::declval<const T&>().robot_gravity)>>
    : std::true_type {};

}  // namespace detail

/// What a robot would stop for, one bit each (RobotTorqueInterface's Output::events).
enum RobotEvent : std::uint8_t {
  kTorqueDiscontinuity = 1,  ///< the command's rate beyond the robot's before any limiter
  kTorqueRange = 2,          ///< |g_r + tau_J_d| beyond T_i
  kNonFiniteCommand = 4      ///< NaN or Inf sent
};

/// The interface's settings: libfranka's defaults for the filter and limitRate's switch.
template <typename Scalar, int N>
struct RobotInterfaceSettings {
  Scalar cutoff_frequency = Scalar(100);  ///< f_c [Hz]; >= 1000: no low-pass
  bool limit_rate = false;                ///< franka::limitRate on tau_J_d (franka_hw: on)
  Vector<Scalar, N> max_rate = Vector<Scalar, N>::Constant(Scalar(1000));  ///< r [N m/s]
  /// T_i of the total-torque event [N m]: unset until given (a Panda's
  /// chains::panda_torque_limits).
  Vector<Scalar, N> torque_limits = Vector<Scalar, N>::Constant(detail::unset<Scalar>());
  Scalar dt = Scalar(1e-3);  ///< the robot's tick (libfranka's kDeltaT) [s]
};

template <class Law, class RobotModel>
class RobotTorqueInterface {
 public:
  /// The law as the robot takes it: itself if its command excludes gravity, else GravityByRobot.
  using Controller = std::conditional_t<detail::gravity_by_robot<Law>::value, Law,
                                        GravityByRobot<Law, RobotModel>>;
  using Scalar = typename Controller::Scalar;
  static constexpr int N = Controller::N;
  static constexpr int M = Controller::M;
  static constexpr int NC = Controller::kStateSize;
  /// The controller's state, then tau_last (the last tau_J_d) and the last command sent.
  static constexpr int kStateSize = NC + 2 * N;
  using JointVector = Vector<Scalar, N>;
  using MeasurementType = typename Controller::MeasurementType;
  using Reference = typename Controller::Reference;
  using InnerState = typename Controller::State;
  using State = Vector<Scalar, kStateSize>;
  using Settings = RobotInterfaceSettings<Scalar, N>;

  /// The controller's output with the total torque the robot applies in u.
  struct Output : Controller::Output {
    State state_dot;                             ///< hides the controller's
    JointVector u_sent = JointVector::Zero();    ///< tau_c, the command without gravity
    JointVector u_robot = JointVector::Zero();   ///< tau_J_d after the low-pass and limitRate
    JointVector u_demand = JointVector::Zero();  ///< the controller's total before any clip
    JointVector gravity = JointVector::Zero();   ///< g_r(q)
    std::uint8_t events = 0;                     ///< RobotEvent bits of this tick
    bool controller_limited = false;  ///< the controller's own clip or clamp changed its command
    bool robot_limited = false;       ///< limitRate changed tau_J_d
  };

  /// \param law        the controller (its command with or without gravity, per kGravityByRobot)
  /// \param robot      the robot's model whose gravity(ws) the robot adds
  /// \param settings   the filter, limitRate and the limits of the events (torque_limits required)
  /// \throws std::invalid_argument naming an invalid setting
  RobotTorqueInterface(const Law& law, const RobotModel& robot, const Settings& settings)
      : inner_(make_controller(law, robot)), robot_(robot), set_(settings) {
    constexpr const char* where = "ictl::RobotTorqueInterface";
    detail::require_positive(where, "cutoff_frequency", settings.cutoff_frequency);
    detail::require_positive_diagonal(where, "max_rate", settings.max_rate);
    detail::require_all_finite(where, "max_rate", settings.max_rate);
    detail::require_positive_diagonal(where, "torque_limits", settings.torque_limits);
    detail::require_all_finite(where, "torque_limits", settings.torque_limits);
    if (!valid_period(settings.dt)) {
      detail::fail(where, ": dt = ", settings.dt, " must lie in (0, ", longest_period<Scalar>(),
                   "] s");
    }
    const Scalar fc = settings.cutoff_frequency;
    a_ = fc >= Scalar(1000) ? Scalar(1)
                            : settings.dt / (settings.dt + Scalar(1) / (Scalar(2 * M_PI) * fc));
  }

  const Controller& controller() const { return inner_; }
  const Settings& settings() const { return set_; }
  /// The low-pass's a (1 without a filter).
  Scalar filter_gain() const { return a_; }
  /// The limits of the total torque (the event's T_i).
  const JointVector& torque_limits() const { return set_.torque_limits; }

  /// The controller's initial state; the robot holding its pose with gravity alone (tau_last = 0,
  /// no command sent before).
  State initial_state(const MeasurementType& m) const {
    State s = State::Zero();
    s.template head<NC>() = inner_.initial_state(m);
    return s;
  }

  /// One tick: the controller's tick, its command without gravity, the events, the robot's
  /// low-pass and limitRate, the total torque.
  Output tick(const MeasurementType& m, const Reference& ref, State& s, Scalar dt) const noexcept {
    InnerState si = s.template head<NC>();
    Output out;
    auto& base = static_cast<typename Controller::Output&>(out);
    base = step(inner_, m, ref, si, dt);
    const JointVector last = s.template segment<N>(NC);
    const JointVector sent_before = s.template tail<N>();
    if constexpr (detail::has_robot_gravity<typename Controller::Output>::value) {
      out.gravity = base.robot_gravity;  // the same model at the same q: evaluated once
    } else {
      out.gravity = robot_.gravity(robot_.workspace(m.q));
    }
    const JointVector& law = detail::law_command(base);
    out.controller_limited = !(law.array() == base.u.array()).all();
    out.u_demand = law + out.gravity;
    out.u_sent = base.u;
    const bool finite = detail::all_of(detail::all_finite(out.u_sent), detail::all_finite(last),
                                       detail::all_finite(out.gravity));
    if (!finite) {
      out.events |= kNonFiniteCommand;
      out.u_robot = detail::all_finite(last) ? last : JointVector::Zero();
      out.u_sent = out.u_robot;
    } else {
      // Beyond r by more than rounding: a limiter at exactly r (1 N m per 1 ms) is not an event.
      const JointVector jump = (out.u_sent - sent_before).cwiseAbs() / set_.dt;
      if ((jump.array() > set_.max_rate.array() * (Scalar(1) + Scalar(1e-9))).any()) {
        out.events |= kTorqueDiscontinuity;
      }
      JointVector tau = last + a_ * (out.u_sent - last);
      if (set_.limit_rate) {
        const JointVector step_max = (set_.max_rate.array() - Scalar(1e-3)).matrix() * set_.dt;
        const JointVector limited = detail::step_towards(tau, last, step_max);
        out.robot_limited = !(limited.array() == tau.array()).all();
        tau = limited;
      }
      out.u_robot = tau;
    }
    const JointVector g = detail::all_finite(out.gravity) ? out.gravity : JointVector::Zero();
    out.u = g + out.u_robot;
    if (!(out.u.cwiseAbs().array() <= set_.torque_limits.array()).all()) {
      out.events |= kTorqueRange;
    }
    const State before = s;
    s.template head<NC>() = si;
    s.template segment<N>(NC) = out.u_robot;
    s.template tail<N>() = out.u_sent;
    out.state_dot = (s - before) / set_.dt;
    return out;
  }

  /// A tick of the robot's dt on an unchanged state.
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    State copy = s;
    return tick(m, ref, copy, set_.dt);
  }

  void constrain(State& s) const noexcept {
    if constexpr (detail::has_constrain<Controller, InnerState>::value) {
      InnerState si = s.template head<NC>();
      inner_.constrain(si);
      s.template head<NC>() = si;
    }
  }

  /// The controller's columns, then the interface's.
  template <class Row>
  void record(const Output& out, const State& s, Row& row) const {
    const InnerState si = s.template head<NC>();
    inner_.record(out, si, row);
    row.add("u_sent", out.u_sent);
    row.add("u_robot", out.u_robot);
    row.add("robot_events", static_cast<double>(out.events));
  }

 private:
  static Controller make_controller(const Law& law, const RobotModel& robot) {
    if constexpr (std::is_same_v<Controller, Law>) {
      return law;
    } else {
      return Controller(law, robot);
    }
  }

  Controller inner_;
  RobotModel robot_;
  Settings set_;
  Scalar a_ = Scalar(1);
};

}  // namespace ictl
