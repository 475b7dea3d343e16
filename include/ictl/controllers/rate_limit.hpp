// A torque-rate limit for a fixed-period loop (beyond the papers): any controller of the library,
// its command moved at most r_i dt per period of length dt towards the law's,
//
//   u_k = u_{k-1} + clamp(u*_k - u_{k-1}, -r dt, r dt),
//
// so |du_i/dt| <= r_i (e.g. the Franka Panda's 1000 N m/s, whose violation stops the robot). u_k
// lies between u_{k-1} and the law's u*_k, so |u_k,i| <= max(|u_{k-1,i}|, |u*_k,i|): a bound
// |u*_i| < T_i that the law guarantees ([SS] (16)) still holds for the limited command by
// induction, from a first command within it. What the limit gives up: while it is active the
// command lags the law's, which the law's own analysis does not cover (docs/theory.md).
//
// The last command is part of the state (after the law's own), advanced by ictl::step with the
// period given here, so every runner with ticks (ictl::step, simulate_sampled, mujoco::run) uses it
// unchanged.
#pragma once

#include <string>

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
  /// \param max_rate   r_i > 0 [N m/s or N/s]
  /// \param period     the loop period dt [s] the limit is applied at
  /// \param u_before   the command before the first tick, when initial_state is not told (e.g.
  ///                   the gravity torque of a robot already holding its start pose)
  RateLimited(const Controller& controller, const JointVector& max_rate, Scalar period,
              const JointVector& u_before = JointVector::Zero())
      : inner_(controller),
        rate_(max_rate),
        period_(period),
        step_(max_rate * period),
        u_before_(u_before) {
    constexpr const char* where = "ictl::RateLimited";
    detail::require_positive_diagonal(where, "max_rate", max_rate);
    detail::require_positive(where, "period", period);
    detail::require_all_finite(where, "u_before", u_before);
  }

  const Controller& controller() const { return inner_; }
  const JointVector& max_rate() const { return rate_; }
  Scalar period() const { return period_; }

  /// The law's initial state and the command before the first tick (the constructor's u_before,
  /// zero unless given: the limit then ramps the first command up at the limited rate).
  State initial_state(const MeasurementType& m) const { return initial_state(m, u_before_); }
  State initial_state(const MeasurementType& m, const JointVector& u_before) const {
    State s;
    s.template head<NC>() = inner_.initial_state(m);
    s.template tail<N>() = u_before;
    return s;
  }

  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    const InnerState si = s.template head<NC>();
    Output out;
    static_cast<typename Controller::Output&>(out) = inner_.evaluate(m, ref, si);
    out.u_law = out.u;
    const JointVector last = s.template tail<N>();
    const JointVector du = (out.u_law - last).cwiseMax(-step_).cwiseMin(step_);
    out.u = last + du;
    out.state_dot.template head<NC>() = static_cast<typename Controller::Output&>(out).state_dot;
    out.state_dot.template tail<N>() = du / period_;  // ictl::step: last += dt * du / dt
    return out;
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
  Controller inner_;
  JointVector rate_;
  Scalar period_;
  JointVector step_;  // r dt
  JointVector u_before_;
};

}  // namespace ictl
