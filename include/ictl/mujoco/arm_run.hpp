// Either law on any arm with MuJoCo as the plant, as ictl::run_arm runs it on the library's (same
// settings, same summary, same columns): the loop of the settings' period, MuJoCo stepping its
// model's timestep in between, under the rate limit, read through the sensor model.
#pragma once

#include <cmath>
#include <utility>

#include "ictl/mujoco/plant.hpp"
#include "ictl/sim/arm_run.hpp"

namespace ictl::mujoco {

/// Runs `law` on the MuJoCo `plant` from s.q0, s.qd0. `truth` is the model the MuJoCo file
/// describes (the chain of the same URDF or MJCF): it gives g(q0), the command before the first
/// tick, and the true parameters of V (31) in row_sink's columns, and its tool point at q0 must be
/// MuJoCo's. s.step is not used: MuJoCo steps its model's timestep, of which s.period must be a
/// whole multiple.
/// \throws std::invalid_argument for invalid settings, a continuous run (MuJoCo has ticks), a
///         period that is not a multiple of the timestep, or a tool point other than truth's
template <int N, int M, class Truth, class Law, class Environment, class Reference, class RowSink>
ArmSummary<N> run_arm(const Plant<N, M>& plant, const Truth& truth, const Law& law,
                      const Environment& environment, const Reference& reference,
                      const ArmRunSettings<N, M>& s, RowSink&& row_sink) {
  constexpr const char* where = "ictl::mujoco::run_arm";
  s.validate(where);
  if (!s.sampled()) {
    ictl::detail::fail(where, ": MuJoCo runs a loop of ticks: give a period");
  }
  const double h = plant.timestep();
  const long steps = std::lround(s.period / h);
  if (steps < 1 || std::abs(static_cast<double>(steps) * h - s.period) > 1e-9 * s.period) {
    ictl::detail::fail(where, ": period = ", s.period, " must be a whole multiple of MuJoCo's ",
                       "timestep ", h);
  }
  plant.set_state(s.q0, s.qd0);
  Vector<double, M> x;
  Matrix<double, M, N> J;
  plant.kinematics(x, J);
  const Vector<double, M> x_truth = truth.position(truth.workspace(s.q0));
  if (!((x - x_truth).norm() <= 1e-6)) {
    ictl::detail::fail(where, ": MuJoCo's tool point at q0 is ", (x - x_truth).norm(),
                       " m from the model's: the plant and the model describe different arms");
  }
  const Vector<double, N>& T = law.torque_limits();
  const Vector<double, N> g0 = truth.gravity(truth.workspace(s.q0)).cwiseMin(T).cwiseMax(-T);
  const RateLimited<Law> limited(law, ictl::detail::effective_rate(s, T), s.period, g0);
  RunSettings rs;
  rs.duration = s.duration;
  rs.steps_per_tick = static_cast<int>(steps);
  rs.log_period = std::max(s.log_period, s.period);
  ArmSummary<N> summary(T, s.duration);
  ictl::detail::summarizing(summary, [&] {
    run(plant, limited, environment, reference, T, rs, SensorModel<double, N, M>(s.sensor),
        [&](const auto& sample) {
          row_sink(limited, sample);
          summary.add(limited, sample, environment);
          ictl::detail::add_orientation(summary, truth, sample);
        });
  });
  return summary;
}

}  // namespace ictl::mujoco
