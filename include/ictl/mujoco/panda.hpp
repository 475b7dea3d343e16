// A Panda scenario's 1 kHz loop with MuJoCo as the plant: the arm holding its tool
// (models/mjcf/panda_tool.xml, the tool point the body "tool_tip"), the Gaz et al. friction of the
// built-in plant, the law behind the scenarios' torque-rate limit (scenarios::panda_rate_limited),
// ten MuJoCo steps per tick. The one setup reproduce_panda and the Panda tests share.
#pragma once

#include <string>
#include <utility>

#include "ictl/mujoco/plant.hpp"
#include "ictl/scenarios/panda.hpp"

namespace ictl::mujoco {

/// Runs `law` (designed on the built-in `plant`) from rest at q0 for `duration` s on MuJoCo's
/// model in `mjcf_file`, calling observe(controller, sample) at every tick.
/// \throws SimulationDiverged when MuJoCo's state stops being finite
template <class Law, class Env, class Traj, class Observe>
void run_panda(const std::string& mjcf_file, const scenarios::PandaChain& plant, const Law& law,
               const Env& env, const Traj& traj, const Vector<double, 7>& q0, double duration,
               Observe&& observe) {
  const auto limited = scenarios::panda_rate_limited(law, plant, q0);
  const auto model = Model::from_file(mjcf_file);
  Plant<7, 3> mplant(model, "tool_tip", Eigen::Matrix3d::Identity());
  mplant.set_friction(chains::panda_friction());
  mplant.set_state(q0, Vector<double, 7>::Zero());
  RunSettings rs;
  rs.duration = duration;
  rs.steps_per_tick = 10;
  run(mplant, limited, env, traj, chains::panda_torque_limits(), rs,
      [&](const auto& sample) { observe(limited, sample); });
}

}  // namespace ictl::mujoco
