// A torque-rate limit for a fixed-period loop (beyond the papers): any controller of the library,
// its command moved at most r_i dt per tick of length dt towards the law's,
//
//   u_k = u_{k-1} + clamp(u*_k - u_{k-1}, -r dt_k, r dt_k),
//
// so |du_i/dt| <= r_i on every tick whatever its length (e.g. the Franka Panda's 1000 N m/s, whose
// violation stops the robot). u_k lies between u_{k-1} and the law's u*_k, so |u_k,i| <=
// max(|u_{k-1,i}|, |u*_k,i|): a bound |u*_i| <= T_i that the law guarantees ([SS] (16), or the
// adaptive law's clip) still holds for the limited command by induction, from a first command
// within it (u_before is checked against the law's limits). What the limit gives up: while it is
// active the command lags the law's, which the law's own analysis does not cover
// (docs/theory.md).
//
// The last command is part of the state (after the law's own). ictl::step calls tick(), which
// advances both by the tick's dt and stores exactly the command sent, so every runner with ticks
// (ictl::step, simulate_sampled, mujoco::run) uses it unchanged. A tick whose dt is not a period,
// or whose law command is not finite, holds the last command and the state (status
// invalid_period, non_finite); the next good tick continues from there.
#pragma once

#include <cmath>
#include <string>

#include "ictl/controllers/fixed_period.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

template <class Controller>
class RateLimited {
 public:
  using Scalar = typename Controller::Scalar;
  static constexpr int N = Controller::N;
  static constexpr int M = Controller::M;
  static constexpr int NC = Controller::kStateSize;
  static constexpr int kStateSize = NC + N;
  /// The law's convention for gravity, kept (ictl::RobotTorqueInterface).
  static constexpr bool kGravityByRobot = detail::gravity_by_robot<Controller>::value;
  using JointVector = Vector<Scalar, N>;
  using MeasurementType = typename Controller::MeasurementType;
  using Reference = typename Controller::Reference;
  using InnerState = typename Controller::State;
  /// The law's state, then the last command u_{k-1}.
  using State = Vector<Scalar, kStateSize>;

  /// The law's output with the limited command in u, the law's own in u_law.
  struct Output : Controller::Output {
    State state_dot;  ///< hides the law's: the whole state's derivative
    JointVector u_law = JointVector::Zero();
  };

  /// \param controller the law
  /// \param max_rate   r_i > 0, finite [N m/s or N/s]
  /// \param period     the loop's nominal period [s], in (0, longest_period()]: the tick evaluate()
  ///                   describes (ictl::step uses each tick's own dt)
  /// \param u_before   the command before the first tick, when initial_state is not told (e.g.
  ///                   the gravity torque of a robot already holding its start pose); within the
  ///                   law's torque limits
  RateLimited(const Controller& controller, const JointVector& max_rate, Scalar period,
              const JointVector& u_before = JointVector::Zero())
      : inner_(controller), rate_(max_rate), period_(period), u_before_(u_before) {
    constexpr const char* where = "ictl::RateLimited";
    detail::require_positive_diagonal(where, "max_rate", max_rate);
    detail::require_all_finite(where, "max_rate", max_rate);
    if (!valid_period(period)) {
      detail::fail(where, ": period = ", period, " must lie in (0, ", longest_period<Scalar>(),
                   "] s");
    }
    check_command_before(u_before);
  }

  const Controller& controller() const { return inner_; }
  const JointVector& max_rate() const { return rate_; }
  Scalar period() const { return period_; }

  /// The law's initial state and the command before the first tick (the constructor's u_before,
  /// zero unless given: the limit then ramps the first command up at the limited rate).
  State initial_state(const MeasurementType& m) const { return initial_state(m, u_before_); }
  State initial_state(const MeasurementType& m, const JointVector& u_before) const {
    check_command_before(u_before);
    State s;
    s.template head<NC>() = inner_.initial_state(m);
    s.template tail<N>() = u_before;
    return s;
  }

  /// One tick of length dt (ictl::step calls it): the law's tick, then its command limited to
  /// r dt from the last one; the state advanced, its last command set to the one returned.
  Output tick(const MeasurementType& m, const Reference& ref, State& s, Scalar dt) const noexcept {
    InnerState si = s.template head<NC>();
    Output out;
    static_cast<typename Controller::Output&>(out) = step(inner_, m, ref, si, dt);
    out.u_law = detail::law_command(static_cast<const typename Controller::Output&>(out));
    const JointVector last = s.template tail<N>();
    const bool period_ok = valid_period(dt);
    if (!detail::all_of(period_ok, detail::all_finite(out.u), detail::all_finite(last))) {
      out.u = hold(last);
      out.status = period_ok ? ControlStatus::non_finite : detail::with_period_fault(out.status);
      out.state_dot.setZero();
      return out;  // the state as it was, law's and limiter's
    }
    const JointVector r_dt = rate_ * dt;
    out.u = detail::step_towards(JointVector(out.u), last, r_dt);
    out.state_dot.template head<NC>() = static_cast<typename Controller::Output&>(out).state_dot;
    out.state_dot.template tail<N>() = (out.u - last) / dt;
    s.template head<NC>() = si;
    s.template tail<N>() = out.u;
    return out;
  }

  /// A tick of the nominal period on an unchanged state (what tick() returns for dt = period).
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    State copy = s;
    return tick(m, ref, copy, period_);
  }

  JointVector compute(const MeasurementType& m, const Reference& ref,
                      const State& s) const noexcept {
    return evaluate(m, ref, s).u;
  }

  void constrain(State& s) const noexcept {
    if constexpr (detail::has_constrain<Controller, InnerState>::value) {
      InnerState si = s.template head<NC>();
      inner_.constrain(si);
      s.template head<NC>() = si;
    }
  }

  /// The law's columns, then the law's own command beside the limited one.
  template <class Row>
  void record(const Output& out, const State& s, Row& row) const {
    const InnerState si = s.template head<NC>();
    inner_.record(out, si, row);
    row.add("u_law", out.u_law);
  }

 private:
  // The command when a tick cannot be limited: the last one, or zero if even that is not finite.
  static JointVector hold(const JointVector& last) noexcept {
    return detail::all_finite(last) ? last : JointVector::Zero();
  }

  void check_command_before(const JointVector& u_before) const {
    constexpr const char* where = "ictl::RateLimited";
    detail::require_all_finite(where, "u_before", u_before);
    const JointVector T = inner_.torque_limits();
    for (int i = 0; i < N; ++i) {
      if (!(std::abs(u_before(i)) <= T(i))) {
        detail::fail(where, ": u_before[", i + 1, "] = ", u_before(i),
                     " exceeds the law's torque limit ", T(i),
                     ": the limited command moves from it, so it must lie within");
      }
    }
  }

  Controller inner_;
  JointVector rate_;
  Scalar period_;
  JointVector u_before_;
};

/// The law under a RateLimited wrapper or not.
template <class C>
const C& law_of(const C& c) {
  return c;
}
template <class C>
const C& law_of(const RateLimited<C>& c) {
  return c.controller();
}

}  // namespace ictl
