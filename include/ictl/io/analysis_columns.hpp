// Columns the scenario runs add to the contract's: the Lyapunov functions of the papers and, for
// [SS], the desired force of its "force error" and the actuator limits. Shared by the built-in,
// MuJoCo and Panda runs (and the Python module) so each is written once.
#pragma once

#include <Eigen/Core>

namespace ictl {

/// [AI]: V of (31) with the plant's true parameters.
template <class Row, class Law, class Output, class State, class DynParams, class KinParams>
void add_impedance_columns(Row& row, const Law& law, const Output& out, const State& s,
                           const DynParams& theta_d, const KinParams& theta_k) {
  row.add("V", law.lyapunov(out, s, theta_d, theta_k));
}

/// [SS]: V of (29); fd, the contact force at the equilibrium (26) for the current x_d (the desired
/// force of Figs. 2 and 5); the limits T_i.
template <class Row, class Law, class Environment, class MeasurementT, class ReferenceT,
          class Output, class Limits>
void add_stiffness_columns(Row& row, const Law& law, const Environment& env, const MeasurementT& m,
                           const ReferenceT& ref, const Output& out, const Limits& T) {
  row.add("V", law.lyapunov(m, ref, out, env));
  const auto xbar_star = law.equilibrium(env, ref.x);
  row.add("fd", env.force(ref.x + xbar_star, decltype(ref.x)::Zero()));
  row.add("limit", T);
}

}  // namespace ictl
