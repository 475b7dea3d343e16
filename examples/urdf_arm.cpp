// Both laws on an arm given only by its URDF (docs/bring_your_own_robot.md, "A URDF in, both
// controllers out"): no line of robot-specific math. The arm is models/urdf/rotradi.urdf; the
// stiffness law presses on a table, the adaptive law tracks a circle in space with its tool length
// unknown, each in the library's simulator and on MuJoCo (models/mjcf/rotradi.xml). Exits non-zero
// when a run does not do what it should, so the tutorial cannot rot.
//
//   ictl_urdf_arm [URDF_DIR MJCF_DIR]
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "ictl/ictl.hpp"
#include "ictl/mujoco/load.hpp"
#include "ictl/mujoco/plant.hpp"
#include "ictl/urdf/load.hpp"

namespace {

// A reference is any class with at(t): here a horizontal circle of radius 5 cm.
struct Circle {
  Eigen::Vector3d centre;
  double radius = 0.05, omega = 2.0;
  ictl::TaskReference<double, 3> at(double t) const {
    ictl::TaskReference<double, 3> r;
    const double c = std::cos(omega * t), s = std::sin(omega * t);
    r.x = centre + radius * Eigen::Vector3d(c, s, 0);
    r.xd = radius * omega * Eigen::Vector3d(-s, c, 0);
    r.xdd = -radius * omega * omega * Eigen::Vector3d(c, s, 0);
    return r;
  }
};

}  // namespace

int main(int argc, char** argv) try {
  const std::string urdf_dir = argc > 2 ? argv[1] : ICTL_URDF_DIR;
  const std::string mjcf_dir = argc > 2 ? argv[2] : ICTL_MJCF_DIR;
  bool ok = true;

  // --- The arm from its URDF; its certified bounds feed the stiffness law's design check. -------
  const ictl::ChainDescription rotradi =
      ictl::urdf::load_chain(urdf_dir + "/rotradi.urdf", "base", "tool");
  using Arm = ictl::ChainModel<double, 3>;
  const Arm arm(rotradi);

  // --- The saturating stiffness law: a set point 5 mm below a table, |u_i| < T_i guaranteed. ----
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Stiffness = ictl::SaturatingStiffnessController<Arm, Sat, SatD>;
  Stiffness::Gains sg;
  sg.K_P << 1500, 1500, 1500;
  sg.K_D << 100, 100, 100;
  sg.T << 50, 150, 15;  // ROTRADI's limits ([SS] Section 5.1)
  const Stiffness stiffness(arm, sg, {Sat(9, 10), Sat(9, 10), Sat(9, 10)},
                            {SatD(3), SatD(3), SatD(3)});
  std::printf("design: %s\n", stiffness.design().report().c_str());

  const Eigen::Vector3d q0(-0.1, 1.4, -1.6);
  const Eigen::Vector3d x0 = arm.position(arm.workspace(q0));
  const ictl::PlaneSurface<double, 3> table(x0 - Eigen::Vector3d(0, 0, 0.03),
                                            Eigen::Vector3d::UnitZ(), 1e4);
  const ictl::SetPoint<double, 3> press(x0 - Eigen::Vector3d(0, 0, 0.035));
  using Press =
      ictl::ClosedLoop<Arm, Stiffness, ictl::PlaneSurface<double, 3>, ictl::SetPoint<double, 3>>;
  Press::Options po;
  po.torque_limit = sg.T;
  const Press loop(arm, stiffness, table, press, po);
  ictl::SimulationSettings set;
  set.duration = 3.0;
  double fe_sim = 0, margin = INFINITY;
  ictl::simulate(loop, loop.initial_state(q0, Eigen::Vector3d::Zero()), set,
                 [&](double t, const Press::State& X) {
                   const auto sig = loop.signals(t, X);
                   fe_sim = sig.measurement.fe.norm();
                   margin = std::min(margin, (sg.T - sig.output.u.cwiseAbs()).minCoeff());
                 });
  // At rest the contact force is that of the equilibrium (26)-(27).
  const double fe_star = table
                             .force(press.at(0).x + stiffness.equilibrium(table, press.at(0).x),
                                    Eigen::Vector3d::Zero())
                             .norm();
  std::printf(
      "stiffness law, simulator: |f_e| = %.4f N at rest, (26) predicts %.4f N; smallest "
      "torque margin %.3g N m\n",
      fe_sim, fe_star, margin);
  ok = ok && margin > 0 && std::abs(fe_sim - fe_star) < 1e-3;

  const auto mj = ictl::mujoco::Model::from_file(mjcf_dir + "/rotradi.xml");
  const ictl::mujoco::Plant<3, 3> plant(mj, "end_effector", Eigen::Matrix3d::Identity());
  plant.set_state(q0, Eigen::Vector3d::Zero());
  ictl::mujoco::RunSettings rs;
  rs.duration = 3.0;
  double fe_mj = 0;
  ictl::mujoco::run(plant, stiffness, table, press, sg.T, rs,
                    [&](const auto& sample) { fe_mj = sample.measurement.fe.norm(); });
  std::printf("stiffness law, MuJoCo: |f_e| = %.4f N at rest\n", fe_mj);
  ok = ok && std::abs(fe_mj - fe_star) < 1e-3;

  // --- The adaptive impedance law with the tool length unknown (0.35 m for 0.45 m). -------------
  using ArmK = ictl::ChainModel<double, 3, 3, 1>;
  const ArmK armk(rotradi, Eigen::Matrix3d::Identity(),
                  {ictl::UncertainTranslation{"tool", Eigen::Vector3d(0, 0, -1)}});
  using Impedance = ictl::AdaptiveImpedanceController<ArmK>;
  Impedance::Gains ig;
  ig.M_d.setConstant(2);
  ig.B_d.setConstant(50);
  ig.K_d.setConstant(150);
  ig.K_D.setConstant(400);
  ig.Gamma_d.setConstant(0.01);
  ig.Gamma_k.setConstant(2.0);
  ig.Lambda_k.setConstant(50);
  ig.lambda = 10;
  ig.lambda_a = 1.0 / 60;
  const ArmK::DynParams theta_d0 = 0.8 * armk.dynamic_parameters();  // 20 % low
  Impedance::Options io;
  io.torque_limit = sg.T;
  const Impedance impedance(armk, ictl::PdPotential<double, 3>(Eigen::Vector3d::Constant(3000)), ig,
                            theta_d0, ArmK::KinParams(0.35), io);
  const Circle circle{x0 + Eigen::Vector3d(-0.05, 0, 0)};
  using Track = ictl::ClosedLoop<ArmK, Impedance, ictl::FreeSpace<double, 3>, Circle>;
  const Track track(armk, impedance, {}, circle);
  set.duration = 10.0;
  double error_sim = 0, tool_sim = 0;
  ictl::simulate(track, track.initial_state(q0, Eigen::Vector3d::Zero()), set,
                 [&](double t, const Track::State& X) {
                   const auto sig = track.signals(t, X);
                   if (t >= 9.0) {
                     error_sim = std::max(error_sim, (sig.reference.x - sig.measurement.x).norm());
                   }
                   tool_sim = sig.controller_state.theta_k_hat()(0);
                 });
  std::printf(
      "adaptive law, simulator: last-second error %.3g mm, tool length estimate %.4f m "
      "(true 0.45)\n",
      1e3 * error_sim, tool_sim);
  ok = ok && error_sim < 5e-3 && std::abs(tool_sim - 0.45) < 5e-3;

  plant.set_state(q0, Eigen::Vector3d::Zero());
  rs.duration = 10.0;
  double error_mj = 0, tool_mj = 0;
  ictl::mujoco::run(
      plant, impedance, ictl::FreeSpace<double, 3>(), circle,
      Eigen::Vector3d(Eigen::Vector3d::Constant(INFINITY)), rs, [&](const auto& sample) {
        if (sample.t >= 9.0) {
          error_mj = std::max(error_mj, (sample.reference.x - sample.measurement.x).norm());
        }
        tool_mj = sample.controller_state.theta_k_hat()(0);
      });
  std::printf("adaptive law, MuJoCo: last-second error %.3g mm, tool length estimate %.4f m\n",
              1e3 * error_mj, tool_mj);
  ok = ok && error_mj < 5e-3 && std::abs(tool_mj - 0.45) < 5e-3;
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ictl_urdf_arm: %s\n", e.what());
  return 1;
}
