// One tick of a controller inside a user's fixed-period loop: the command for this tick's
// measurement, and the controller state advanced by one period with the measurement held
// (zero-order hold, forward Euler on the state derivative the controller reports). Built on
// evaluate(), so the loop runs the same law the simulator integrates. A dt that is not a period
// (NaN, Inf, <= 0, beyond longest_period()) leaves the state where it was and is reported as
// ControlStatus::invalid_period; the command is the law's for this tick's measurement.
#pragma once

#include "ictl/core/types.hpp"

namespace ictl {

/// \param controller  any controller with evaluate(measurement, reference, state)
/// \param measurement this tick's sensor readings
/// \param reference   the desired motion at this tick
/// \param state       the controller's state, advanced in place by dt
/// \param dt         the time since the last tick [s], in (0, longest_period()]
/// \returns the controller's output for this tick (output.u is the torque to send)
template <class Controller>
typename Controller::Output step(const Controller& controller,
                                 const typename Controller::MeasurementType& measurement,
                                 const typename Controller::Reference& reference,
                                 typename Controller::State& state,
                                 typename Controller::Scalar dt) noexcept {
  if constexpr (detail::has_tick<Controller>::value) {
    return controller.tick(measurement, reference, state, dt);
  } else {
    typename Controller::Output out = controller.evaluate(measurement, reference, state);
    if (!valid_period(dt)) {
      out.status = detail::with_period_fault(out.status);
      return out;
    }
    state += dt * out.state_dot;
    if constexpr (detail::has_constrain<Controller, typename Controller::State>::value) {
      controller.constrain(state);  // e.g. the box of the estimates
    }
    return out;
  }
}

}  // namespace ictl
