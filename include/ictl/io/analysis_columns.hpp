// Columns the scenario runs add to the contract's: the Lyapunov functions of the papers and, for
// [SS], the desired force of its "force error" and the actuator limits. Shared by the built-in,
// MuJoCo and Panda runs (and the Python module) so each is written once.
#pragma once

#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ictl/core/pose.hpp"

namespace ictl {

/// The pose tasks' columns (CONVENTIONS "Pose tasks"): the tool frame's orientation qw..qz of the
/// plant at the measured q; for a pose law's reference its target qdw..qdz and the contact moment
/// me (the law's own eo is among its columns).
template <class Row, class Plant, class MeasurementT, class ReferenceT>
void add_pose_columns(Row& row, const Plant& plant, const MeasurementT& m, const ReferenceT& ref) {
  const Eigen::Quaterniond q(plant.orientation(plant.workspace(m.q)));
  row.add("qw", q.w());
  row.add("qx", q.x());
  row.add("qy", q.y());
  row.add("qz", q.z());
  if constexpr (detail::is_pose_reference<ReferenceT>::value) {
    row.add("qdw", ref.q_d.w());
    row.add("qdx", ref.q_d.x());
    row.add("qdy", ref.q_d.y());
    row.add("qdz", ref.q_d.z());
    row.add("me", m.me);
  }
}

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
