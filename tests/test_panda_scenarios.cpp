// The claims of the Panda scenarios (include/ictl/scenarios/panda.hpp, docs/reproduction.md) and
// of the comparison of controllers (scenarios/arena.hpp, docs/comparison.md), in
// the 1 kHz loop with the torque-rate limit, the form a Panda user runs: the stiffness law settles
// on the table with the contact force of (26), keeps contact while sliding, never reaches a torque
// limit and never moves faster than 1000 N m/s; the adaptive law tracks in free space with the tool
// and payload unknown and identifies both; MuJoCo and the built-in plant agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ictl/scenarios/arena.hpp"
#include "ictl/scenarios/panda.hpp"
#include "ictl/scenarios/panda_runner.hpp"
#include "ictl/sim/run_report.hpp"
#include "ictl/urdf/load.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/arena.hpp"
#include "ictl/mujoco/panda.hpp"
#endif

namespace {

namespace sc = ictl::scenarios;
using Vec3 = Eigen::Vector3d;
using Vec7 = ictl::Vector<double, 7>;

const sc::PandaModels& models() {
  static const sc::PandaModels m{
      ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda.urdf", "panda_link0",
                             "panda_link8"),
      ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda_tool.urdf", "panda_link0",
                             "panda_tool_tip")};
  return m;
}

// The command against the limits: smallest margin, largest rate between ticks, counted from the
// torque before the first tick (the robot holding its pose: the gravity torque at q0).
struct Torques {
  Vec7 T = ictl::chains::panda_torque_limits(), last;
  double margin = INFINITY, rate = 0;
  explicit Torques(const sc::PandaChain& plant, const Vec7& q0)
      : last(plant.gravity(plant.workspace(q0))) {}
  void add(const Vec7& u) {
    margin = std::min(margin, (T - u.cwiseAbs()).minCoeff());
    rate = std::max(rate, (u - last).cwiseAbs().maxCoeff() / 1e-3);
    last = u;
  }
};

struct StiffnessRun {
  double fe_end = 0, fe_star = 0, qd_end = 0, fe_min_sliding = INFINITY;
  Torques torques;
  StiffnessRun(const sc::PandaChain& plant, const Vec7& q0) : torques(plant, q0) {}
  Eigen::MatrixXd x;  // the tool point at every ms
};

StiffnessRun run_stiffness(const sc::PandaStiffnessScenario& s) {
  const auto setup = sc::PandaStiffnessSetup::make(s, models());
  StiffnessRun r(setup.plant, s.q0);
  r.fe_star =
      setup.table
          .force(setup.x_press + setup.law.equilibrium(setup.table, setup.x_press), Vec3::Zero())
          .norm();
  r.x.resize(3, static_cast<Eigen::Index>(std::lround(s.duration * 1e3)) + 1);
  Eigen::Index k = 0;
  sc::run_panda(
      sc::PandaLoop::sampled, setup.plant, setup.law, setup.table, setup.path, s.q0, s.duration,
      [&](const auto&, const auto& sample) {
        r.torques.add(sample.output.u);
        r.fe_end = sample.measurement.fe.norm();
        r.qd_end = sample.measurement.qd.norm();
        if (s.sliding() && sample.t >= s.settle && sample.t <= s.settle + 2 * s.slide_time) {
          r.fe_min_sliding = std::min(r.fe_min_sliding, r.fe_end);
        }
        r.x.col(k++) = sample.measurement.x;
      });
  return r;
}

TEST(PandaScenarios, StiffnessPressSettlesWithTheForceOf26WithinTheLimits) {
  const StiffnessRun r = run_stiffness(sc::panda_stiffness_press());
  std::printf(
      "press, 1 kHz: |f_e| = %.6g N at rest (|qd| %.2g), (26) %.6g N; smallest margin "
      "%.3g N m; largest rate %.4g N m/s\n",
      r.fe_end, r.qd_end, r.fe_star, r.torques.margin, r.torques.rate);
  // At rest the law's equilibrium is (26) exactly; the Panda's friction is zero at rest.
  // Measured 1e-11 N.
  EXPECT_LT(r.qd_end, 1e-6);
  EXPECT_NEAR(r.fe_end, r.fe_star, 1e-6);
  EXPECT_GT(r.fe_star, 1.0);         // it presses (3.9 N: M_P,z of the envelope)
  EXPECT_GT(r.torques.margin, 0.0);  // measured 9.25 N m; guaranteed > 0 by (22)
  EXPECT_LE(r.torques.rate, 1000 * (1 + 1e-9));
}

TEST(PandaScenarios, StiffnessSlideKeepsContactAndReturnsToTheEquilibrium) {
  const StiffnessRun r = run_stiffness(sc::panda_stiffness_slide());
  std::printf("slide, 1 kHz: |f_e| >= %.4g N while sliding, %.6g N at the end ((26) %.6g N)\n",
              r.fe_min_sliding, r.fe_end, r.fe_star);
  EXPECT_GT(r.fe_min_sliding, 0.5 * r.fe_star);  // measured 3.64 of 3.90 N
  EXPECT_NEAR(r.fe_end, r.fe_star, 1e-6);
  EXPECT_GT(r.torques.margin, 0.0);
  EXPECT_LE(r.torques.rate, 1000 * (1 + 1e-9));
}

TEST(PandaScenarios, ImpedanceTracksAndIdentifiesTheUnknownToolAndPayload) {
  const sc::PandaImpedanceScenario s;
  const auto setup = sc::PandaImpedanceSetup::make(s, models());
  const double flange = setup.model.kinematic_parameters()(0);
  const double tool_true = setup.plant.kinematic_parameters()(0) - flange;
  const double mass_true = setup.plant.dynamic_parameters()(60);
  const double turn = 2 * M_PI / s.omega;
  double err_free = 0, tool_free = 0, mass_end = 0, fe_max = 0;
  std::size_t indefinite = 0;
  Torques torques(setup.plant, s.q0);
  using Law = sc::PandaImpedanceSetup::Law;
  sc::run_panda(sc::PandaLoop::sampled, setup.plant, setup.law, setup.wall, setup.circle, s.q0,
                s.duration, [&](const auto&, const auto& sample) {
                  const Law::State st = sample.controller_state.template head<Law::kStateSize>();
                  torques.add(sample.output.u);
                  if (sample.t >= s.t_shift - turn && sample.t < s.t_shift) {
                    err_free =
                        std::max(err_free, (sample.reference.x - sample.measurement.x).norm());
                    tool_free = st.theta_k_hat()(0) - flange;
                  }
                  mass_end = st.theta_d_hat()(60);
                  fe_max = std::max(fe_max, sample.measurement.fe.norm());
                  indefinite += !sample.output.inertia_estimate_positive;
                });
  std::printf(
      "impedance, 1 kHz: last free turn error %.3g mm; tool %.5f m (true %.4f, guess "
      "%.3f); link 7 mass %.4g kg (true %.4g); max |f_e| %.3g N; margin %.3g N m; rate "
      "%.4g N m/s\n",
      1e3 * err_free, tool_free, tool_true, s.tool_guess, mass_end, mass_true, fe_max,
      torques.margin, torques.rate);
  EXPECT_LT(err_free, 1e-3);                           // measured 0.46 mm
  EXPECT_NEAR(tool_free, tool_true, 1e-3);             // measured 0.08 mm from 30 mm off
  EXPECT_NEAR(mass_end, mass_true, 0.05 * mass_true);  // measured 0.1 % from 64 % off
  EXPECT_EQ(indefinite, 0U);                           // the projection keeps M^ physical
  EXPECT_GT(fe_max, 5.0);                              // the wall is reached (11.8 N)
  EXPECT_GT(torques.margin, 0.0);
  // The law's first command is the bare arm's gravity torque, 1.3 kg short of the plant's: the
  // limit ramps it in (without the limit: a jump of 7e3 N m/s).
  EXPECT_LE(torques.rate, 1000 * (1 + 1e-9));
}

// The slide with the tool held perpendicular to the table, friction at its tip pushing a moment
// about the flange, at 1 kHz under the rate limit, read through a sensor (encoder noise, a
// tachometer's, 0.1 N on the force, one tick late): the pose law holds the tilt where the position
// law, on the same scene, lets the tool lean; both keep contact and stay within the limits.
const sc::SensorLevels& pose_sensor() {
  static const sc::SensorLevels l = [] {
    sc::SensorLevels s;
    s.q_noise = 2e-5;
    s.qd_noise = 2e-3;
    s.fe_noise = 0.1;
    s.delay = 1;
    return s;
  }();
  return l;
}

TEST(PandaScenarios, ThePoseLawHoldsTheToolUprightWhileSlidingWithFriction) {
  const sc::PandaStiffnessScenario s = sc::panda_stiffness_slide_pose();
  const auto setup = sc::PandaStiffnessSetup::make(s, models());
  const auto pose = sc::run_panda_stiffness_pose(s, setup, sc::PandaLoop::sampled, pose_sensor(),
                                                 [](const auto&, const auto&) {});
  sc::PandaStiffnessScenario same = s;
  same.pose = false;
  const auto setup1 = sc::PandaStiffnessSetup::make(same, models());
  const auto position = sc::run_panda_stiffness(same, setup1, sc::PandaLoop::sampled, pose_sensor(),
                                                [](const auto&, const auto&) {});
  std::printf(
      "slide with friction, 1 kHz, sensor: tilt up to %.3g deg (pose law) against %.3g deg "
      "(position law); at the end %.3g / %.3g deg; |f_e| >= %.3g / %.3g N while sliding; margins "
      "%.3g / %.3g N m; rates %.4g / %.4g N m/s; (26) %.3g / %.3g N\n",
      pose.tilt_max * 180 / M_PI, position.tilt_max * 180 / M_PI, pose.tilt_end * 180 / M_PI,
      position.tilt_end * 180 / M_PI, pose.lift, position.lift, pose.torque.margin,
      position.torque.margin, pose.torque.rate.worst, position.torque.rate.worst, pose.fe_star,
      position.fe_star);
  EXPECT_FALSE(pose.end.diverged);
  EXPECT_FALSE(position.end.diverged);
  EXPECT_LT(pose.tilt_max, 0.5 * position.tilt_max);  // measured 0.68 against 8.03 degrees
  EXPECT_GT(pose.lift, 0.0);
  EXPECT_GT(pose.torque.margin, 0.0);
  EXPECT_EQ(pose.torque.clipped, 0U);
  EXPECT_LE(pose.torque.rate.worst, 1000 * (1 + 1e-9));
}

// The unknown tool with its orientation held (the adaptive law on the pose), 1 kHz: the tool stays
// within a degree of its start orientation (the position law lets it turn by 19 degrees on the
// same circle), the command within the limits and the rate limit. With the orientation held the
// tool length is unobservable in free motion: its velocity regressor is w x (R e_z), zero while
// w = 0, so the estimate stays at the guess; a fact of the task, held here so the docs' reading of
// it stays true.
TEST(PandaScenarios, ThePoseLawHoldsTheUnknownToolsOrientationOnTheCircle) {
  const sc::PandaImpedanceScenario s = sc::panda_impedance_tool_pose();
  const auto setup = sc::PandaImpedanceSetup::make(s, models());
  const auto sum = sc::run_panda_impedance(s, setup, sc::PandaLoop::sampled, sc::SensorLevels(),
                                           [](const auto&, const auto&) {});
  std::printf(
      "pose impedance, 1 kHz: tilt up to %.3g deg; last free turn error %.3g mm; tool %.5f m "
      "(true %.4f, guess %.3f); link 7 mass %.4g kg (true %.4g); margin %.3g N m; rate %.4g "
      "N m/s; M^ indefinite in %zu samples\n",
      sum.tilt_max * 180 / M_PI, 1e3 * sum.free_err, sum.tool_free, sum.tool_true, s.tool_guess,
      sum.mass_end, sum.mass_true, sum.torque.margin, sum.torque.rate.worst, sum.indefinite);
  EXPECT_FALSE(sum.end.diverged);
  EXPECT_LT(sum.tilt_max, M_PI / 180);             // measured 0.386 degrees
  EXPECT_LT(sum.free_err, 2e-3);                   // measured 1.03 mm
  EXPECT_NEAR(sum.tool_free, s.tool_guess, 1e-3);  // measured 0.4 mm from the guess
  EXPECT_GT(sum.torque.margin, 0.0);
  EXPECT_EQ(sum.torque.clipped, 0U);
  EXPECT_LE(sum.torque.rate.worst, 1000 * (1 + 1e-9));
}

#ifdef ICTL_HAVE_MUJOCO
const std::string kPandaTool = std::string(ICTL_MODEL_DIR) + "/mjcf/panda_tool.xml";

TEST(PandaScenarios, MuJoCoAndTheBuiltInPlantAgree) {
  // The press on MuJoCo (panda_tool.xml, the same friction) against the built-in plant, both in
  // the same 1 kHz loop. They differ in how a step treats the stiff contact and the friction:
  // MuJoCo holds them over each 0.1 ms step, the built-in RK4 evaluates them at every stage; at
  // the impact on the 10^4 N/m table that gives the largest difference (measured 0.056 mm).
  const sc::PandaStiffnessScenario s = sc::panda_stiffness_press();
  const StiffnessRun built_in = run_stiffness(s);
  const auto setup = sc::PandaStiffnessSetup::make(s, models());
  double dx = 0, fe_end = 0;
  Eigen::Index k = 0;
  ictl::mujoco::run_panda(kPandaTool, setup.plant, setup.law, setup.table, setup.path, s.q0,
                          s.duration, [&](const auto&, const auto& sample) {
                            dx = std::max(dx, (sample.measurement.x - built_in.x.col(k++)).norm());
                            fe_end = sample.measurement.fe.norm();
                          });
  std::printf(
      "MuJoCo against the built-in plant: max |x_mj - x| = %.3g mm, final |f_e| %.6g vs "
      "%.6g N\n",
      1e3 * dx, fe_end, built_in.fe_end);
  EXPECT_LT(dx, 2e-4);
  EXPECT_NEAR(fe_end, built_in.fe_end, 1e-6);
}

// The same agreement for every pose scene: one 1 kHz loop of the pose law on each plant, the tool
// point and the tool's axis compared at every ms.
struct Gap {
  double x = 0, axis = 0;
};
template <class Law, class Env, class Traj>
Gap mujoco_gap(const Law& law, const sc::PandaChain& plant, const Env& env, const Traj& traj,
               const Vec7& q0, double duration) {
  std::vector<Vec3> x, z;
  sc::run_panda(sc::PandaLoop::sampled, plant, law, env, traj, q0, duration,
                [&](const auto&, const auto& sample) {
                  x.push_back(sample.measurement.x);
                  z.push_back(plant.orientation(plant.workspace(sample.measurement.q)).col(2));
                });
  Gap g;
  std::size_t k = 0;
  ictl::mujoco::run_panda(
      kPandaTool, plant, law, env, traj, q0, duration, [&](const auto&, const auto& sample) {
        const Vec3 zk = plant.orientation(plant.workspace(sample.measurement.q)).col(2);
        g.x = std::max(g.x, (sample.measurement.x - x[k]).norm());
        g.axis = std::max(g.axis, std::atan2(zk.cross(z[k]).norm(), zk.dot(z[k])));
        ++k;
      });
  EXPECT_EQ(k, x.size());
  return g;
}

TEST(PandaScenarios, MuJoCoAndTheBuiltInPlantAgreeOnEveryPoseScene) {
  for (const auto& s : {sc::panda_stiffness_press_pose(), sc::panda_stiffness_slide_pose()}) {
    const auto setup = sc::PandaStiffnessSetup::make(s, models());
    const Gap g =
        mujoco_gap(*setup.pose_law, setup.plant, setup.table, *setup.pose_path, s.q0, s.duration);
    std::printf("%s: MuJoCo against the built-in plant: max |dx| = %.3g mm, tool axis %.3g deg\n",
                s.name.c_str(), 1e3 * g.x, g.axis * 180 / M_PI);
    // Measured 5.3 um and 3.5e-4 degrees (the slower pose press strikes the table more softly
    // than the position one); asked: an order of magnitude above.
    EXPECT_LT(g.x, 5e-5);
    EXPECT_LT(g.axis, 1e-4);
  }
  const sc::PandaImpedanceScenario s = sc::panda_impedance_tool_pose();
  const auto setup = sc::PandaImpedanceSetup::make(s, models());
  const Gap g =
      mujoco_gap(*setup.pose_law, setup.plant, setup.wall, *setup.pose_circle, s.q0, s.duration);
  std::printf("%s: MuJoCo against the built-in plant: max |dx| = %.3g mm, tool axis %.3g deg\n",
              s.name.c_str(), 1e3 * g.x, g.axis * 180 / M_PI);
  EXPECT_LT(g.x, 5e-5);  // measured 3.0 um and 5.1e-4 degrees
  EXPECT_LT(g.axis, 1e-4);
}
#endif

// The run reports on known traces: a command cycling +-1 N m at 1 kHz (2000 N m/s reversing every
// tick, the bang-bang of an unstable sampled damping held by its bound) chatters, the same cycle at
// 0.4 N m (800 N m/s, below the burst rate) and a smooth ramp do not; an error that grows from
// 0.5 mm to 0.7 m is growing, one that decays is not.
TEST(RunReports, ChatterAndErrorGrowthOnKnownTraces) {
  auto chatter_of = [](double amplitude, bool alternate) {
    ictl::TorqueRate<2> r;
    for (int k = 0; k <= 1000; ++k) {
      const double u = alternate ? amplitude * ((k % 2) ? 1.0 : -1.0) : amplitude * 1e-3 * k;
      r.add(1e-3 * k, Eigen::Vector2d(0.0, u));
    }
    return r;
  };
  const auto bang = chatter_of(1.0, true);
  EXPECT_TRUE(bang.chatters());
  EXPECT_EQ(bang.chatter_joint(), 2);
  EXPECT_GT(bang.chatter_fraction(), 0.99);
  EXPECT_NEAR(bang.worst, 2000, 1e-9);
  EXPECT_FALSE(chatter_of(0.4, true).chatters());
  EXPECT_FALSE(chatter_of(5000, false).chatters());  // 5000 N m/s, but never reversing
  auto growth_of = [](double early, double late) {
    ictl::ErrorGrowth g;
    g.duration = 10;
    for (int k = 0; k <= 10000; ++k) {
      const double t = 1e-3 * k;
      g.add(t, t < 5 ? early : late);
    }
    return g;
  };
  EXPECT_TRUE(growth_of(5e-4, 0.7).growing());
  EXPECT_NEAR(growth_of(5e-4, 0.7).factor(), 700, 1e-9);  // against the 1 mm floor
  EXPECT_FALSE(growth_of(0.01, 1e-4).growing());
  EXPECT_FALSE(growth_of(1e-4, 5e-3).growing());  // 5 mm from 0.1 mm: below 10 mm
}

// --- The comparison's claims (docs/comparison.md), on shortened scenes of the library's plant.
// Thresholds: about half-way between the measured values of the controllers they separate.

sc::ArenaFigures arena_run(const std::string& scene, double duration, sc::ArenaController c,
                           sc::ArenaTuning t) {
  for (sc::ArenaScene s : sc::arena_scenes()) {
    if (s.name == scene) {
      s.duration = duration;
      return sc::run_arena(sc::ArenaSetup::make(s, models()), c, t).figures;
    }
  }
  ADD_FAILURE() << "no scene " << scene;
  return {};
}

// The 0.4 m and 90 degree step: the stiffness law's command stays within T (0.30 of T, measured)
// and nothing would stop the robot; robosuite's OSC demands 3.4 T and jumps at 71 000 N m/s,
// libfranka's joint impedance 400 T behind its rate limit (an oscillation grows), the clip layer
// 1.25 T (clipped, no stop); Franka's own example stays within (0.29 T: soft, rate-clamped).
TEST(Arena, TheStepKeepsTheStiffnessLawWithinTheLimitsAndNotTheLinearLaws) {
  using C = sc::ArenaController;
  const auto m = sc::ArenaTuning::matched, d = sc::ArenaTuning::defaults;
  for (const C law : {C::ss_spsd, C::ss_spd}) {
    const auto f = arena_run("step", 1.5, law, m);
    EXPECT_LT(f.max_u_over_T, 0.65) << sc::arena_name(law);
    EXPECT_EQ(f.samples_at_limit, 0) << sc::arena_name(law);
    EXPECT_EQ(f.stop_events, 0) << sc::arena_name(law);
  }
  const auto osc = arena_run("step", 1.5, C::osc, d);
  EXPECT_GT(osc.max_u_over_T, 2.0);
  EXPECT_GT(osc.stop_events, 10);
  EXPECT_GT(osc.max_rate, 10000);
  const auto joint = arena_run("step", 1.5, C::joint_impedance, d);
  EXPECT_GT(joint.max_u_over_T, 10);
  EXPECT_GT(joint.stop_events, 100);
  const auto clip = arena_run("step", 1.5, C::clip_layer, d);
  EXPECT_GT(clip.samples_at_limit, 0);
  EXPECT_EQ(clip.stop_events, 0);
  const auto franka = arena_run("step", 1.5, C::franka_ci, d);
  EXPECT_LT(franka.max_u_over_T, 0.65);
  EXPECT_EQ(franka.stop_events, 0);
}

// An unknown 2 kg payload on the circle: the stiffness law's bounded task force (M_P = 9.3 N per
// axis) cannot carry 19.6 N and the arm sinks (0.70 m rms in 3 s, measured); the adaptive law
// learns it (1.5 mm); Franka's example at the matched stiffness sags 4.1 cm.
TEST(Arena, AnUnknownPayloadIsWhereTheBoundCosts) {
  using C = sc::ArenaController;
  const auto m = sc::ArenaTuning::matched;
  EXPECT_GT(arena_run("payload", 3.0, C::ss_spsd, m).pose_rms, 0.3);
  EXPECT_LT(arena_run("payload", 3.0, C::ai, m).pose_rms, 0.005);
  const double franka = arena_run("payload", 3.0, C::franka_ci, m).pose_rms;
  EXPECT_GT(franka, 0.02);
  EXPECT_LT(franka, 0.08);
}

// The table 2 cm higher than assumed: the stiffness law's force stays at what it was designed for
// (4.52 N for SPD against 4.55 N; 3.16 N for SP-SD, held back by the joints' Coulomb friction),
// while the linear laws at the same stiffness press 2 cm harder (Franka's example +18 N, OSC
// +22 N, measured).
TEST(Arena, ATableHigherThanAssumedLeavesTheStiffnessLawsForceBounded) {
  using C = sc::ArenaController;
  const auto m = sc::ArenaTuning::matched;
  EXPECT_LT(std::abs(arena_run("press_high", 3.0, C::ss_spd, m).force_error), 0.5);
  const double spsd = arena_run("press_high", 3.0, C::ss_spsd, m).force_error;
  EXPECT_LT(spsd, 0.0);
  EXPECT_GT(spsd, -3.0);
  EXPECT_GT(arena_run("press_high", 3.0, C::franka_ci, m).force_error, 10.0);
  EXPECT_GT(arena_run("press_high", 3.0, C::osc, m).force_error, 10.0);
}

// Where the library's adaptive law fails (docs/comparison.md, "Reading"): at an impact on the
// 10^4 N/m table its contact loop is unstable (1.6 kN peak at 0.25 m/s, measured), where Franka's
// example at the same stiffness peaks at 10.5 N.
TEST(Arena, TheAdaptiveLawsContactIsUnstableAtAnImpact) {
  using C = sc::ArenaController;
  const auto m = sc::ArenaTuning::matched;
  const auto ai = arena_run("impact_025", 2.0, C::ai, m);
  EXPECT_GT(ai.force_peak, 500);
  EXPECT_GT(ai.max_u_over_T, 10);
  EXPECT_LT(arena_run("impact_025", 2.0, C::franka_ci, m).force_peak, 30);
}

// Where the baselines track better: [SS]'s laws are set-point laws with a bounded damping force,
// so on the 16 cm/s circle SP-SD lags (74 mm rms over the first 3 s, measured), OSC at the matched
// stiffness follows to 12 mm and the adaptive law, with its feedforward, to 0.2 mm.
TEST(Arena, OnTheCircleTheSetPointLawLagsTheTrackingLaws) {
  using C = sc::ArenaController;
  const auto m = sc::ArenaTuning::matched;
  EXPECT_GT(arena_run("tracking", 3.0, C::ss_spsd, m).pose_rms, 0.04);
  EXPECT_LT(arena_run("tracking", 3.0, C::osc, m).pose_rms, 0.025);
  EXPECT_LT(arena_run("tracking", 3.0, C::ai, m).pose_rms, 0.002);
}

#ifdef ICTL_HAVE_MUJOCO
// The comparison's MuJoCo plant (mujoco/arena.hpp: the rotor inertia and the payload written into
// the model) runs the same physics as the library's: the press on the high table agrees to 0.01 N
// and 10 um (measured: to the printed digits).
TEST(Arena, MujocoAgreesWithTheLibrarysPlant) {
  sc::ArenaScene s = sc::arena_scenes()[1];
  ASSERT_EQ(s.name, "press_high");
  s.duration = 2.0;
  s.payload = 0.5;  // the payload's path too
  const auto setup = sc::ArenaSetup::make(s, models());
  for (const auto c : {sc::ArenaController::ss_spsd, sc::ArenaController::franka_ci}) {
    const auto t = sc::arena_tunings(c).front();
    const auto ours = sc::run_arena(setup, c, t).figures;
    ictl::mujoco::ArenaPlant plant(std::string(ICTL_MODEL_DIR) + "/mjcf/panda_tool.xml", setup);
    const auto theirs = sc::run_arena(setup, c, t, plant).figures;
    EXPECT_GT(ours.force_final, 1.0) << sc::arena_name(c);
    EXPECT_NEAR(ours.force_final, theirs.force_final, 0.01) << sc::arena_name(c);
    EXPECT_NEAR(ours.position_final, theirs.position_final, 1e-5) << sc::arena_name(c);
  }
}
#endif

}  // namespace
