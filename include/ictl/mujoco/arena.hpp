// The comparison's plant on MuJoCo (scenarios/arena.hpp): the Panda holding its tool
// (models/mjcf/panda_tool.xml, the tool point the body "tool_tip"), with the scene's rotor
// inertia and unknown payload written into the model, the Gaz et al. friction of the built-in
// plant and the same table, ten 0.1 ms MuJoCo steps per 1 ms of a tick.
#pragma once

#include <string>

#include "ictl/mujoco/plant.hpp"
#include "ictl/scenarios/arena.hpp"

namespace ictl::mujoco {

class ArenaPlant {
 public:
  using Vec7 = Vector<double, 7>;

  /// \param mjcf_file the Panda with its tool (models/mjcf/panda_tool.xml)
  /// \param s         the scene's setup: its payload, rotor inertia, table and q0
  /// \throws std::invalid_argument when the file has no body "panda_payload" or site "tool_tip", or
  ///         its timestep is not 0.1 ms
  ArenaPlant(const std::string& mjcf_file, const scenarios::ArenaSetup& s)
      : model_(Model::from_file(mjcf_file)),
        plant_(model_, "tool_tip", Eigen::Matrix3d::Identity()),
        table_(s.table) {
    mjModel* m = model_.model();
    if (!(std::abs(m->opt.timestep - 1e-4) < 1e-12)) {
      detail::fail("ictl::mujoco::ArenaPlant: the model's timestep is ", m->opt.timestep,
                   " s; the arena's ticks are counted in 0.1 ms steps");
    }
    const int payload = mj_name2id(m, mjOBJ_BODY, "panda_payload");
    if (payload < 0) {
      detail::fail("ictl::mujoco::ArenaPlant: no body 'panda_payload' in ", mjcf_file);
    }
    m->body_mass[payload] += s.scene.payload;  // at the payload's centre of mass: no inertia added
    for (int i = 0; i < 7; ++i) {
      m->dof_armature[i] = s.nominal.armature;
    }
    mj_setConst(m, model_.data());
    plant_.set_friction(chains::panda_friction());
    plant_.set_state(s.q0, Vec7::Zero());
  }
  ArenaPlant(const ArenaPlant&) = delete;
  ArenaPlant& operator=(const ArenaPlant&) = delete;

  PoseMeasurement<double, 7> truth() const {
    PoseMeasurement<double, 7> m;
    m.q = plant_.q();
    m.qd = plant_.qd();
    Eigen::Vector3d x;
    Matrix<double, 3, 7> J;
    plant_.kinematics(x, J);
    m.x = x;
    m.fe = table_.force(x, J * m.qd);
    return m;
  }

  /// tau held for `steps` MuJoCo steps, the table's force evaluated at every one.
  void advance(const Vec7& tau, int steps) {
    Eigen::Vector3d x;
    Matrix<double, 3, 7> J;
    plant_.kinematics(x, J);
    for (int j = 0; j < steps; ++j) {
      plant_.apply(tau, J, table_.force(x, J * plant_.qd()));
      plant_.advance();
      plant_.refresh();
      plant_.kinematics(x, J);
    }
  }

 private:
  Model model_;
  Plant<7, 3> plant_;
  PlaneSurface<double, 3> table_;
};

}  // namespace ictl::mujoco
