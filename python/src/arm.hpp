// Either law on a chain with a user's reference, environment, sensor and period, on the library's
// plant or on MuJoCo (ictl::run_arm, sim/arm_run.hpp): the arguments of ictl.simulate and the run,
// instantiated once per law type in arm.cpp.
#pragma once

#include <optional>
#include <string>
#include <type_traits>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/pose_stiffness.hpp"
#include "ictl/controllers/potentials.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/environment/space_environment.hpp"
#include "ictl/saturation/functions.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/trajectories/space_reference.hpp"
#include "models.hpp"

namespace ictl::python {

/// What ictl.simulate was given, the law and its model aside.
struct ArmRunArgs {
  ModelPtr plant;  ///< the arm as it is (by default the law's own model)
  SpaceReference<double> reference;
  SpaceEnvironment<double> environment;
  py::handle q0, qd0, rate_limit;
  double duration = 0, period = 0, step = 1e-4;
  std::optional<SensorLevels> sensor;
  std::string mujoco;  ///< a URDF or MJCF file for MuJoCo as the plant ("" : the library's)
  double mujoco_timestep = 1e-4;  ///< MuJoCo's step for a URDF (an MJCF sets its own)
  bool columns = true;
  py::handle orientation;  ///< a pose law's q_d (w, x, y, z) held; None: the tool's at q0
};

template <int N>
using ChainStiffness =
    SaturatingStiffnessController<Chain<N>, LinearTanhSaturation<double>, HardSaturation<double>>;
template <int N, class Potential>
using ChainAdaptive = AdaptiveImpedanceController<Chain<N>, Potential>;
// The pose laws (rotation= given), on chains of 6 and 7 joints.
template <int N>
using ChainPoseStiffness = SaturatingPoseStiffnessController<Chain<N>, LinearTanhSaturation<double>,
                                                             HardSaturation<double>>;
template <int N>
using ChainAdaptivePose = AdaptivePoseImpedanceController<Chain<N>>;

/// A law whose reference is the pose (built with rotation=).
template <class Law>
constexpr bool is_pose_law = std::is_same_v<typename Law::Reference, PoseReference<double>>;

/// What ictl.simulate runs: a law object of the module with the model it was built on.
struct LawBase {
  virtual ~LawBase() = default;
  virtual py::tuple simulate(const ArmRunArgs& a) const = 0;
  ModelPtr model;  ///< what it was built on: the plant of ictl.simulate unless told
};

/// (columns, summary) of the run of `law` as `a` says (defined for the chain laws in arm.cpp).
template <class Law>
py::tuple simulate_arm(const Law& law, const ArmRunArgs& a);

template <class Law>
constexpr bool is_chain_law = false;
template <int N>
constexpr bool is_chain_law<ChainStiffness<N>> = N == 3 || N == 6 || N == 7;
template <int N>
constexpr bool is_chain_law<ChainAdaptive<N, PdPotential<double, 3>>> = N == 3 || N == 6 || N == 7;
template <int N>
constexpr bool is_chain_law<ChainAdaptive<N, TanhPotential<double, 3>>> =
    N == 3 || N == 6 || N == 7;
template <int N>
constexpr bool is_chain_law<ChainPoseStiffness<N>> = N == 6 || N == 7;
template <int N>
constexpr bool is_chain_law<ChainAdaptivePose<N>> = N == 6 || N == 7;

/// simulate_arm for a chain's law; a TypeError for the closed forms.
template <class Law>
py::tuple simulate_any(const Law& law, const ArmRunArgs& a) {
  if constexpr (is_chain_law<Law>) {
    return simulate_arm(law, a);
  } else {
    throw py::type_error(
        "ictl.simulate runs a law on a chain (ictl.chain, ictl.load_urdf); the papers' robots "
        "run in their scenarios (ictl.run)");
  }
}

}  // namespace ictl::python
