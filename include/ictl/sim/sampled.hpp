// A controller run by a fixed-period loop, as on a robot: at each tick t_k = k dt the controller
// reads the plant and ictl::step returns the command and advances the controller's state; the
// command, after the actuator limits, is held (zero-order hold) while the plant is integrated over
// the period by RK4 substeps. Use it to check gains at a real loop rate; ClosedLoop + simulate is
// the continuous formulation that this converges to as dt -> 0. A measurement model (sensor noise,
// quantisation, bias, delay) sits between plant and controller.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "ictl/controllers/fixed_period.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/rk4.hpp"
#include "ictl/sim/sample.hpp"
#include "ictl/sim/simulate.hpp"

namespace ictl {

struct SampledSettings {
  double period = 1e-3;      ///< controller period dt [s]
  int substeps = 4;          ///< RK4 steps of the plant per period
  double duration = 10.0;    ///< simulated time [s]
  double log_period = 1e-3;  ///< observer called every log_period (a whole number of periods)
};

/// Returns the final packed state [q; qd; controller state] of `loop` (a ClosedLoop), starting at
/// X0. At every tick the plant is read through `sensor` (a measurement model,
/// sim/measurement_model.hpp). observer(sample) is called at t = 0 and every log_period, before
/// that tick's step, with an ictl::Sample: the plant's true state and what the controller read, the
/// reference, the output, the controller state and the applied torque.
template <class Loop, class Sensor, class Observer>
typename Loop::State simulate_sampled(const Loop& loop, const typename Loop::State& X0,
                                      const SampledSettings& s, const Sensor& sensor,
                                      Observer&& observer) {
  constexpr const char* where = "ictl::simulate_sampled";
  detail::require_positive(where, "period", s.period);
  detail::require_non_negative(where, "duration", s.duration);
  if (s.substeps < 1) {
    detail::fail(where, ": substeps = ", s.substeps, " must be >= 1");
  }
  SimulationSettings grid_settings;
  grid_settings.step = s.period;
  grid_settings.duration = s.duration;
  grid_settings.log_period = s.log_period;
  const detail::StepGrid grid = detail::make_grid(grid_settings);

  constexpr int N = Loop::N;
  using JointVector = typename Loop::JointVector;
  using PlantState = Vector<typename Loop::Scalar, 2 * N>;
  using Controller = std::decay_t<decltype(loop.controller())>;
  typename Loop::State X = X0;
  typename Loop::ControllerState c = X0.template tail<Loop::NC>();
  auto sensor_state = sensor.initial_state();
  Sample<Controller> sample;
  const double h = s.period / s.substeps;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * s.period;
    const JointVector q = X.template head<N>(), qd = X.template segment<N>(N);
    detail::check_state(loop, X, t, grid_settings.divergence_bound);
    const auto truth = loop.measure(q, qd);
    const auto measured = detail::read(sensor, truth, sensor_state);
    const auto ref = loop.trajectory().at(t);
    const auto before = c;
    const auto out = step(loop.controller(), measured, ref, c, s.period);
    const JointVector tau = loop.saturate(out.u);
    if (k % grid.log_every == 0 || k == grid.steps) {
      sample.t = t;
      sample.measurement = truth;
      sample.measured = measured;
      sample.reference = ref;
      sample.output = out;
      sample.controller_state = before;
      sample.tau = tau;
      observer(static_cast<const Sample<Controller>&>(sample));
    }
    if (k == grid.steps) {
      break;
    }
    PlantState y;
    y << q, qd;
    auto f = [&](double, const PlantState& z) -> PlantState {
      PlantState d;
      d << z.template tail<N>(),
          loop.plant_acceleration(z.template head<N>(), z.template tail<N>(), tau);
      return d;
    };
    for (int j = 0; j < s.substeps; ++j) {
      y = rk4_step(f, t + j * h, y, h);
    }
    X.template head<2 * N>() = y;
    X.template tail<Loop::NC>() = c;
  }
  return X;
}

/// The same with exact measurements.
template <class Loop, class Observer>
typename Loop::State simulate_sampled(const Loop& loop, const typename Loop::State& X0,
                                      const SampledSettings& s, Observer&& observer) {
  const ExactMeasurement<typename Loop::Scalar, Loop::N, Loop::M> exact;
  return simulate_sampled(loop, X0, s, exact, std::forward<Observer>(observer));
}

}  // namespace ictl
