// The paper scenarios with MuJoCo as the plant (models/mjcf): the controller, gains, reference
// and contact law of the scenario; the loop at MuJoCo's step (1e-4 s) with the command held over
// each step. MuJoCo's joints carry the viscous friction as damping; the Coulomb levels are not
// modelled there, so the scenario's plant drops them too (as_on_mujoco) and the two plants agree.
#pragma once

#include <string>
#include <type_traits>

#include "ictl/mujoco/plant.hpp"
#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"

namespace ictl::mujoco {

/// [AI] on MuJoCo: no Coulomb friction, and the MJCF model's bodies as the plant's theta_d.
inline scenarios::ImpedanceScenario as_on_mujoco(scenarios::ImpedanceScenario s) {
  s.coulomb_friction = false;
  s.plant_dynamics = TwoLinkArm<double>::Bodies().theta_d();
  return s;
}
/// [SS] on MuJoCo: no Coulomb friction.
inline scenarios::StiffnessScenario as_on_mujoco(scenarios::StiffnessScenario s) {
  s.coulomb_friction = false;
  return s;
}

/// The robot's MJCF file (in models/mjcf) and its task map: [AI]'s arm moves in the world's x-z
/// plane, task (x1, x2) = world (x, z).
inline const char* model_file(const scenarios::ImpedanceScenario&) { return "two_link_arm.xml"; }
inline const char* model_file(const scenarios::StiffnessScenario& s) {
  return s.robot == scenarios::StiffnessScenario::Robot::scara ? "scara.xml" : "rotradi.xml";
}
inline Eigen::Matrix<double, 2, 3> task_map(const scenarios::ImpedanceScenario&) {
  return (Eigen::Matrix<double, 2, 3>() << 1, 0, 0, 0, 0, 1).finished();
}
inline Eigen::Matrix3d task_map(const scenarios::StiffnessScenario&) {
  return Eigen::Matrix3d::Identity();
}

/// Runs scenario s (as given: apply as_on_mujoco first for the agreeing plant) on MuJoCo from
/// the MJCF files in mjcf_dir, calling observe(loop, sample) every 1 ms; `loop` is the scenario's
/// closed loop (its controller, environment and reference; its plant is the built-in model).
/// \throws SimulationDiverged when MuJoCo's state stops being finite
template <class Scenario, class Observe>
void run_scenario(const Scenario& s, const std::string& mjcf_dir, Observe&& observe) {
  const auto model = Model::from_file(mjcf_dir + "/" + model_file(s));
  scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    constexpr int N = Loop::N;
    constexpr int M = Loop::M;
    const Plant<N, M> plant(model, "end_effector", task_map(s));
    plant.set_state(X0.template head<N>(), X0.template segment<N>(N));
    RunSettings rs;
    rs.duration = s.duration;
    run(plant, loop.controller(), loop.environment(), loop.trajectory(),
        loop.options().torque_limit, rs, [&](const auto& sample) { observe(loop, sample); });
  });
}

}  // namespace ictl::mujoco
