// Benchmark peer: the 2-DOF arm of [AI] as a MuJoCo model (Debian libmujoco-dev), integrated by
// MuJoCo's own RK4 (mj_step), with the torque applied through qfrc_applied.
#pragma once

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "peers/arm_bodies.hpp"

namespace ictl_bench::mujoco {

/// MJCF of the arm from its link data: hinges about -y so that, with z up,
/// x = l1 sin q1 + l2 sin(q1 + q2) and z = -l1 cos q1 - l2 cos(q1 + q2) as in [AI].
inline std::string arm_mjcf(double timestep, const ArmBodies& b) {
  char xml[1024];
  std::snprintf(xml, sizeof xml, R"(<mujoco model="ictl_two_link_arm">
  <option timestep="%.17g" integrator="RK4" gravity="0 0 %.17g"/>
  <worldbody>
    <body name="link1">
      <joint name="q1" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      <body name="link2" pos="0 0 %.17g">
        <joint name="q2" type="hinge" axis="0 -1 0"/>
        <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)",
                timestep, -b.g, -b.lc1, b.m1, b.I1, b.I1, b.I1, -b.l1, -b.lc2, b.m2, b.I2, b.I2,
                b.I2);
  return xml;
}

class Arm {
 public:
  explicit Arm(double timestep, const ArmBodies& bodies = ArmBodies()) {
    const std::string xml = arm_mjcf(timestep, bodies);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "arm.xml", static_cast<int>(xml.size())) != 0) {
      throw std::runtime_error("mujoco: cannot make the VFS file");
    }
    const int i = mj_findFileVFS(vfs.get(), "arm.xml");
    std::memcpy(vfs->filedata[i], xml.data(), xml.size());
    char error[1000] = "";
    m_ = mj_loadXML("arm.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (m_ == nullptr) {
      throw std::runtime_error(std::string("mujoco: ") + error);
    }
    d_ = mj_makeData(m_);
  }
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;
  ~Arm() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }

  void set_state(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
    for (int i = 0; i < 2; ++i) {
      d_->qpos[i] = q(i);
      d_->qvel[i] = qd(i);
    }
  }
  Eigen::Vector2d q() const { return Eigen::Vector2d(d_->qpos[0], d_->qpos[1]); }
  Eigen::Vector2d qd() const { return Eigen::Vector2d(d_->qvel[0], d_->qvel[1]); }
  double time() const { return d_->time; }

  /// One mj_step (RK4) with the joint torque tau held over the step.
  void step(const Eigen::Vector2d& tau) {
    d_->qfrc_applied[0] = tau(0);
    d_->qfrc_applied[1] = tau(1);
    mj_step(m_, d_);
  }

  /// M(q) and C(q, qd) qd + g(q) (MuJoCo's bias force) at the current state.
  void dynamics(Eigen::Matrix2d& M, Eigen::Vector2d& bias) {
    mj_forward(m_, d_);
    mjtNum dense[4];
    mj_fullM(m_, dense, d_->qM);
    M << dense[0], dense[1], dense[2], dense[3];
    bias << d_->qfrc_bias[0], d_->qfrc_bias[1];
  }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

}  // namespace ictl_bench::mujoco
