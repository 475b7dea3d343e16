// A user's own arm, end to end (docs/bring_your_own_robot.md, "A URDF in, both controllers out"):
// the PUMA 560 of models/urdf/puma560.urdf (written from published numbers by
// scripts/models/puma560.py), its rotor inertias from the datasheet, both laws at 1 kHz reading
// the arm through a sensor model, on the library's plant and on MuJoCo loading the same URDF. No
// line of robot-specific math. Exits non-zero when a run does not do what it should, so the
// tutorial cannot rot.
//
// Then the pose: the stiffness law holding the tool's orientation as well (puma560_stiffness_pose),
// and the adaptive law tracking the circle with it held (puma560_impedance_pose).
//
//   ictl_urdf_arm [URDF_DIR [OUT_DIR]]   (OUT_DIR: write each run's columns as CSV)
#include <cmath>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <string>

#include "ictl/ictl.hpp"
#include "ictl/mujoco/arm_run.hpp"
#include "ictl/urdf/load.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The run's sensor: encoder noise and rounding, velocity, position and force-sensor noise.
ictl::SensorSettings<double, 6, 3> sensor() {
  ictl::SensorSettings<double, 6, 3> s;
  s.q_noise.setConstant(1e-5);
  s.qd_noise.setConstant(1e-3);
  s.x_noise.setConstant(1e-5);
  s.fe_noise.setConstant(0.1);
  s.q_resolution.setConstant(1e-5);
  s.seed = 7;
  return s;
}

// The run's columns into OUT_DIR/<name>.csv when a directory is given (closed, and so written, at
// the end of main).
std::deque<std::unique_ptr<ictl::CsvWriter>> files;

template <class Environment, class Truth>
auto csv(const std::string& out, const std::string& name, const Environment& env,
         const Truth& truth) {
  ictl::CsvWriter* w = nullptr;
  if (!out.empty()) {
    files.push_back(std::make_unique<ictl::CsvWriter>(out + "/" + name + ".csv"));
    w = files.back().get();
  }
  return [w, &env, &truth](const auto& controller, const auto& sig) {
    if (w != nullptr) {
      ictl::record_arm_row(w->begin_row(), controller, sig, env, truth, true);
      w->end_row();
    }
  };
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string file = std::string(argc > 1 ? argv[1] : ICTL_URDF_DIR) + "/puma560.urdf";
  const std::string out = argc > 2 ? argv[2] : "";
  bool ok = true;
  auto check = [&](bool good, const char* what) {
    std::printf("  %s: %s\n", what, good ? "ok" : "FAILED");
    ok = ok && good;
  };

  // --- The arm: its URDF, and the rotors URDF has no field for (G^2 J_m, kg m^2). -------------
  const ictl::ChainDescription bare = ictl::urdf::load_chain(file, "base_link", "tool0");
  const ictl::ChainDescription puma = ictl::with_armature(bare, {{"joint1", 0.784},
                                                                 {"joint2", 2.3248},
                                                                 {"joint3", 0.5769},
                                                                 {"joint4", 0.1908},
                                                                 {"joint5", 0.1707},
                                                                 {"joint6", 0.1941}});
  using Arm = ictl::ChainModel<double, 6>;  // 6 joints, the tool point's position: n > m = 3
  const Arm arm(puma);
  Vec6 T;
  T << 90, 190, 90, 20, 20, 20;
  const double period = 1e-3;

  // --- The tuning tool's advice: the largest bounds with |u_i| < T_i guaranteed. ---------------
  const double null_bound = 1.0;
  const auto env = ictl::stiffness_envelope<double, 6, 3>(
      T, arm.gravity_bound(), arm.jacobian_bound(), ictl::StiffnessForm::sp_sd, Vec3::Ones(),
      Vec3::Constant(ictl::default_envelope_split<double>()),
      ictl::default_envelope_margin<double>(), null_bound);
  std::printf("envelope: %s\n", env.report().c_str());

  // --- The saturating stiffness law, checked at the loop's period. -----------------------------
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Stiffness = ictl::SaturatingStiffnessController<Arm, Sat, SatD>;
  Stiffness::Gains sg;
  sg.K_P << 1500, 1500, 1500;
  sg.K_D << 100, 100, 100;
  sg.T = T;
  sg.null_damping = 20;
  sg.null_bound = null_bound;
  sg.loop_period = period;  // the constructor rejects a damping whose sampled loop is unstable
  auto sp = [&](int j) { return Sat(0.9 * env.M_P(j), env.M_P(j)); };
  const std::array<Sat, 3> s_P{sp(0), sp(1), sp(2)};
  const std::array<SatD, 3> s_D{SatD(env.M_D(0)), SatD(env.M_D(1)), SatD(env.M_D(2))};
  const Stiffness stiffness(arm, sg, s_P, s_D);
  std::printf("stiffness law, %s\n", stiffness.sampled_loop().report().c_str());
  // Without its rotors the wrist is 100 times lighter: the same damping is unstable at 1 kHz.
  try {
    const Stiffness light(Arm(bare), sg, s_P, s_D);
    check(false, "the same gains on the arm without its rotors are rejected");
  } catch (const std::invalid_argument& e) {
    std::printf("without the rotors: %s\n", e.what());
    check(true, "the same gains on the arm without its rotors are rejected");
  }

  // The press: the tool 2 cm above a table, the set point 1 cm into it, at 1 kHz through the
  // sensor, under a 1000 N m/s rate limit as a robot's interface would have, for 3 s from rest.
  Vec6 q0;
  q0 << 0, -M_PI / 4, M_PI / 2 + 0.3, 0, 0.6, 0;
  const Vec3 x0 = arm.position(arm.workspace(q0));
  const ictl::SpaceEnvironment<double> table(
      ictl::PlaneSurface<double, 3>(x0 - Vec3(0, 0, 0.02), Vec3::UnitZ(), 2e4));
  const auto press = ictl::SpaceReference<double>::hold(x0 - Vec3(0, 0, 0.03));
  ictl::ArmRunSettings<6> run;
  run.q0 = q0;
  run.duration = 3.0;
  run.period = period;
  run.sensor = sensor();
  run.rate_limit.setConstant(1000);
  const auto on_sim =
      ictl::run_arm(arm, stiffness, table, press, run, csv(out, "urdf_arm_press", table, arm));
  std::printf("stiffness law, 1 kHz, library plant: %s\n", on_sim.report().c_str());
  check(!on_sim.end.diverged && std::abs(on_sim.fe_tail - on_sim.fe_star) < 0.05 &&
            on_sim.margin > 0 && !on_sim.rate.chatters(),
        "at rest at the force of (26), within the limits, no chatter");

  // MuJoCo loads the same URDF; from_urdf gives it the rotors, the step and RK4.
  const auto mj = ictl::mujoco::Model::from_urdf(file, puma, 1e-4);
  const ictl::mujoco::Plant<6, 3> plant(mj, mj.tool_body(puma), ictl::normalize(puma).tool,
                                        Eigen::Matrix3d::Identity());
  const auto on_mj = ictl::mujoco::run_arm(plant, arm, stiffness, table, press, run,
                                           csv(out, "urdf_arm_press_mujoco", table, arm));
  std::printf("stiffness law, 1 kHz, MuJoCo: %s\n", on_mj.report().c_str());
  check(!on_mj.end.diverged && std::abs(on_mj.fe_tail - on_mj.fe_star) < 0.05 &&
            !on_mj.rate.chatters(),
        "MuJoCo alike");

  // --- The adaptive impedance law: a circle with the tool length unknown (0.07 m for 0.10), ----
  // under the same rate limit (without it the sensor's velocity noise, through K_D, moves the
  // command by up to 3.6 N m from tick to tick: the run report counts it as chatter).
  using ArmK = ictl::ChainModel<double, 6, 3, 1>;
  const ArmK armk(puma, Eigen::Matrix3d::Identity(),
                  {ictl::UncertainTranslation{"tool", Vec3::UnitZ()}});
  using Impedance = ictl::AdaptiveImpedanceController<ArmK>;
  Impedance::Gains ig;
  ig.M_d.setConstant(2);
  ig.B_d.setConstant(60);
  ig.K_d.setConstant(150);
  ig.K_D.setConstant(400);
  ig.Gamma_d.setConstant(1e-3);
  ig.Gamma_k.setConstant(0.5);
  ig.Lambda_k.setConstant(250);
  ig.lambda = 10;
  ig.lambda_a = 1.0 / 60;
  Impedance::Options io;
  io.torque_limit = T;
  io.posture = q0;
  io.posture_stiffness.setConstant(20);
  io.posture_damping.setConstant(3);
  io.loop_period = period;
  ArmK::KinParams tool_guess = armk.kinematic_parameters();
  tool_guess(0) -= 0.03;  // the tool guessed 3 cm short
  const Impedance impedance(armk, ictl::PdPotential<double, 3>(Vec3::Constant(3000)), ig,
                            armk.dynamic_parameters(), tool_guess, io);
  std::printf("adaptive law, %s\n", impedance.sampled_loop().report().c_str());
  const Vec3 start = armk.position(armk.workspace(q0));
  const auto circle = ictl::SpaceReference<double>::circle(
      start - Vec3(0.05, 0, 0), Vec3(0, 0.3, 1), start, 2 * M_PI / 4, 2.0);
  const ictl::SpaceEnvironment<double> free;
  run.duration = 12.0;
  const double tool_true = armk.kinematic_parameters()(0);
  const auto track_sim =
      ictl::run_arm(armk, impedance, free, circle, run, csv(out, "urdf_arm_track", free, armk));
  std::printf("adaptive law, 1 kHz, library plant: %s; tool offset estimate %.4f m (true %.4f)\n",
              track_sim.report().c_str(), track_sim.theta_k_end(0), tool_true);
  check(!track_sim.end.diverged && track_sim.error_tail < 2e-3 &&
            std::abs(track_sim.theta_k_end(0) - tool_true) < 2e-3 && !track_sim.growth.growing() &&
            !track_sim.rate.chatters(),
        "tracks to 2 mm, the tool identified to 2 mm");

  const auto track_mj = ictl::mujoco::run_arm(plant, armk, impedance, free, circle, run,
                                              csv(out, "urdf_arm_track_mujoco", free, armk));
  std::printf("adaptive law, 1 kHz, MuJoCo: %s; tool offset estimate %.4f m\n",
              track_mj.report().c_str(), track_mj.theta_k_end(0));
  check(!track_mj.end.diverged && track_mj.error_tail < 2e-3 &&
            std::abs(track_mj.theta_k_end(0) - tool_true) < 2e-3,
        "MuJoCo alike");

  // --- The pose: the tool's orientation at q0 held as well. ------------------------------------
  // The stiffness law: 4 N m of every joint's headroom given to the rotation (M_R = 3, M_W = 1),
  // the position part designed against what is left (ictl_tune --rotation-bound 4 --rotation-split
  // 0.25 prints the same envelope), the same press.
  const auto env_pose = ictl::pose_stiffness_envelope<double, 6, 3>(
      T, arm.gravity_bound(), arm.jacobian_bound(), arm.prismatic_joints(),
      ictl::StiffnessForm::sp_sd, Vec3::Ones(),
      Vec3::Constant(ictl::default_envelope_split<double>()), 4.0, 0.25,
      ictl::default_envelope_margin<double>(), null_bound);
  std::printf("pose envelope: %s\n", env_pose.report().c_str());
  using PoseStiffness = ictl::SaturatingPoseStiffnessController<Arm, Sat, SatD>;
  const auto& envp = env_pose.position;
  auto spp = [&](int j) { return Sat(0.9 * envp.M_P(j), envp.M_P(j)); };
  PoseStiffness::RotationGains rg;
  rg.K_R = 100;
  rg.K_W = 5;
  const PoseStiffness pose_stiffness(arm, sg, {spp(0), spp(1), spp(2)},
                                     {SatD(envp.M_D(0)), SatD(envp.M_D(1)), SatD(envp.M_D(2))}, rg,
                                     Sat(0.9 * env_pose.M_R, env_pose.M_R), SatD(env_pose.M_W));
  const Eigen::Quaterniond q_hold(arm.orientation(arm.workspace(q0)));
  const ictl::HeldOrientation<double, ictl::SpaceReference<double>> press_pose(press, q_hold);
  run.duration = 6.0;  // the press settles more slowly with the orientation held
  const auto pose_sim = ictl::run_arm(arm, pose_stiffness, table, press_pose, run,
                                      csv(out, "puma560_stiffness_pose", table, arm));
  std::printf("pose stiffness law, 1 kHz, library plant: %s\n", pose_sim.report().c_str());
  // Not yet at rest after 6 s (the residual of (26) still decays: 2.15 N at 3 s, 1.25 N at 6 s).
  check(!pose_sim.end.diverged &&
            std::abs(pose_sim.fe_tail - pose_sim.fe_star) < 0.05 * pose_sim.fe_star &&
            pose_sim.margin > 0 && pose_sim.angle_end < 0.2 * M_PI / 180 &&
            !pose_sim.rate.chatters(),
        "near the force of (26) (5 %), the orientation held to 0.2 degrees, within the limits");
  const auto pose_mj = ictl::mujoco::run_arm(plant, arm, pose_stiffness, table, press_pose, run,
                                             csv(out, "puma560_stiffness_pose_mujoco", table, arm));
  std::printf("pose stiffness law, 1 kHz, MuJoCo: %s\n", pose_mj.report().c_str());
  check(!pose_mj.end.diverged && std::abs(pose_mj.fe_tail - pose_sim.fe_tail) < 0.05 &&
            std::abs(pose_mj.angle_end - pose_sim.angle_end) < 0.01 * M_PI / 180,
        "MuJoCo alike (the force to 0.05 N, the orientation to 0.01 degrees)");

  // The adaptive law on the pose (m = n = 6, the square case): the circle with the tool's
  // orientation held and its length unknown. It starts where [J_v; J_w] is well conditioned
  // (sigma_min / sigma_max = 0.15). At the press's q0 it is 0.012: on the circle from there the
  // damped inverse acts in most ticks and the 1 kHz loop diverges at 1.78 s.
  using PoseImpedance = ictl::AdaptivePoseImpedanceController<ArmK>;
  PoseImpedance::Gains pg;
  static_cast<Impedance::Gains&>(pg) = ig;
  pg.rotation.M_d = 0.05;  // the Panda scenario's rotational impedance (docs/reproduction.md)
  pg.rotation.B_d = 1.5;
  pg.rotation.K_d = 5;
  pg.rotation.K_P = 75;
  pg.rotation.K_D = 10;
  PoseImpedance::Options po = io;
  po.posture_stiffness.setZero();  // no self-motion left to shape: m = n
  po.posture_damping.setZero();
  Vec6 q_pose;
  q_pose << 0, -1.0, 0.5, 0, 1.0, 0;
  const PoseImpedance pose_impedance(armk, ictl::PdPotential<double, 3>(Vec3::Constant(3000)), pg,
                                     armk.dynamic_parameters(), tool_guess, po);
  const auto ws_pose = armk.workspace(q_pose);
  const Vec3 start_pose = armk.position(ws_pose);
  const ictl::HeldOrientation<double, ictl::SpaceReference<double>> circle_pose(
      ictl::SpaceReference<double>::circle(start_pose - Vec3(0.05, 0, 0), Vec3(0, 0.3, 1),
                                           start_pose, 2 * M_PI / 4, 2.0),
      Eigen::Quaterniond(armk.orientation(ws_pose)));
  run.q0 = q_pose;
  run.duration = 12.0;
  const auto track_pose = ictl::run_arm(armk, pose_impedance, free, circle_pose, run,
                                        csv(out, "puma560_impedance_pose", free, armk));
  std::printf("adaptive pose law, 1 kHz, library plant: %s; tool offset estimate %.4f m\n",
              track_pose.report().c_str(), track_pose.theta_k_end(0));
  // With the orientation held the tool length is unobservable (w x R e_z = 0): it stays a guess.
  check(!track_pose.end.diverged && track_pose.error_tail < 1e-3 &&
            track_pose.angle_end < 0.1 * M_PI / 180 && !track_pose.growth.growing() &&
            !track_pose.rate.chatters() && track_pose.margin > 0,
        "tracks to 1 mm with the orientation held to 0.1 degrees, within the limits");
  const auto track_pose_mj =
      ictl::mujoco::run_arm(plant, armk, pose_impedance, free, circle_pose, run,
                            csv(out, "puma560_impedance_pose_mujoco", free, armk));
  std::printf("adaptive pose law, 1 kHz, MuJoCo: %s\n", track_pose_mj.report().c_str());
  check(!track_pose_mj.end.diverged && track_pose_mj.error_tail < 1e-3 &&
            std::abs(track_pose_mj.angle_end - track_pose.angle_end) < 0.01 * M_PI / 180,
        "MuJoCo alike (to 1 mm, the orientation to 0.01 degrees)");

  for (auto& f : files) {
    f->close();
  }
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ictl_urdf_arm: %s\n", e.what());
  return 1;
}
