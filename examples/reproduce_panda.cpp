// Runs the Franka Panda scenarios (include/ictl/scenarios/panda.hpp) and writes
// <out>/<scenario>.csv (continuous formulation), <scenario>_1khz.csv (a 1 kHz loop, zero-order
// hold, the 1000 N m/s torque-rate limit) and, with MuJoCo, <scenario>_mujoco.csv (the same 1 kHz
// loop on MuJoCo, models/mjcf/panda_tool.xml), then prints a summary of each run. A pose scenario
// (`_pose`) runs the pose law and, beside it, the position law on the same scene
// (<scenario>_position_law.csv, continuous), for the tool's tilt side by side. No control math
// lives here.
//
//   ictl_reproduce_panda [--out DIR] [--urdf DIR] [--mjcf DIR] [all | SCENARIO...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#include "ictl/io/analysis_columns.hpp"
#include "ictl/io/csv.hpp"
#include "ictl/io/record.hpp"
#include "ictl/scenarios/panda_runner.hpp"
#include "ictl/urdf/load.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/panda.hpp"
#endif

namespace {

namespace sc = ictl::scenarios;
using Vec3 = Eigen::Vector3d;
using Vec7 = ictl::Vector<double, 7>;

enum class Runner { continuous, sampled, mujoco };
const char* suffix(Runner r) {
  return r == Runner::continuous ? "" : r == Runner::sampled ? "_1khz" : "_mujoco";
}
const char* describe(Runner r) {
  return r == Runner::continuous ? "continuous law, RK4 at 1e-4 s, no rate limit"
         : r == Runner::sampled
             ? "1 kHz loop (zero-order hold, plant RK4 at 1e-4 s), rate limit 1000 N m/s"
             : "1 kHz loop on MuJoCo (RK4 at 1e-4 s), rate limit 1000 N m/s";
}

struct Paths {
  std::string out = "results", urdf = ICTL_URDF_DIR, mjcf = ICTL_MJCF_DIR;
};

// What every run reports: the command against the limits and its rate.
void print_torque(const sc::PandaTorqueReport& t) {
  std::printf("  peak |u_i| = (");
  for (int i = 0; i < 7; ++i) {
    std::printf("%s%.3g", i ? ", " : "", t.peak(i));
  }
  std::printf(") N m against T = (87 x4, 12 x3): smallest margin %.3g N m (joint %d)\n", t.margin,
              t.margin_joint);
  std::printf("  largest |du_i/dt| between 1 ms samples: %.4g N m/s (joint %d) against 1000: %s\n",
              t.rate.worst, t.rate.joint, t.rate.worst < 1000 * (1 + 1e-9) ? "within" : "EXCEEDED");
  std::printf("  %s\n", t.rate.chatters()
                            ? "CHATTER: the command reverses beyond 1000 N m/s tick after tick"
                            : "no chatter");
  if (t.clipped) {
    std::printf("  THE COMMAND REACHED THE TORQUE LIMITS (clipped) in %zu samples\n", t.clipped);
  } else {
    std::printf("  the command never reached the torque limits\n");
  }
}

// A diverged run: say where, and fail.
void check_end(const sc::RunEnd& end) {
  if (end.diverged) {
    throw std::runtime_error(end.what);
  }
}

// Runs `law` on the plant by `runner` and calls observe(controller, sample) every 1 ms.
template <class Law, class Env, class Traj, class Observe>
void run(Runner runner, const sc::PandaChain& plant, const Law& law, const Env& env,
         const Traj& traj, const Vec7& q0, double duration, const Paths& paths, Observe&& observe) {
  if (runner != Runner::mujoco) {
    sc::run_panda(runner == Runner::continuous ? sc::PandaLoop::continuous : sc::PandaLoop::sampled,
                  plant, law, env, traj, q0, duration, observe);
    return;
  }
#ifdef ICTL_HAVE_MUJOCO
  // The same 1 kHz loop on MuJoCo: the arm with its tool from panda_tool.xml, the same friction.
  ictl::mujoco::run_panda(paths.mjcf + "/panda_tool.xml", plant, law, env, traj, q0, duration,
                          observe);
#else
  (void)paths;
#endif
}

std::string csv_path(const Paths& p, const std::string& name, Runner r) {
  return (std::filesystem::path(p.out) / (name + suffix(r) + ".csv")).string();
}

void run_stiffness(const sc::PandaStiffnessScenario& s, const sc::PandaModels& models, Runner r,
                   const Paths& paths, const std::string& name) {
  const sc::PandaStiffnessSetup setup = sc::PandaStiffnessSetup::make(s, models);
  const std::string path = csv_path(paths, name, r);
  ictl::CsvWriter csv(path);
  const auto& table = setup.table;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const auto sink = [&](const auto& ctrl, const auto& sig) {
    auto& row = csv.begin_row();
    ictl::record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau, ctrl,
                         sig.controller_state);
    ictl::add_stiffness_columns(row, sc::law_of(ctrl), table, sig.measurement, sig.reference,
                                sig.output, T);
    ictl::add_pose_columns(row, setup.plant, sig.measurement, sig.reference);
    csv.end_row();
  };
  const auto sum = sc::summarize_panda<sc::PandaStiffnessSummary>(
      s, setup,
      [&](auto&& observe) {
        if (s.pose) {
          run(r, setup.plant, *setup.pose_law, table, *setup.pose_path, s.q0, s.duration, paths,
              observe);
        } else {
          run(r, setup.plant, setup.law, table, setup.path, s.q0, s.duration, paths, observe);
        }
      },
      sink);
  check_end(sum.end);
  csv.close();
  std::printf("%s%s: %.1f s, %s\n", name.c_str(), suffix(r), s.duration, describe(r));
  if (s.pose) {
    std::printf(
        "  the pose law: the tool held perpendicular to the table (k_R = %.3g N m/rad, M_R = %.3g, "
        "M_W = %.3g N m), the position part designed against T - %.3g N m; friction at the tip "
        "mu = %.2g, %.3g N s/m\n",
        s.K_R, s.M_R, s.M_W, s.M_R + s.M_W, s.friction.mu, s.friction.viscous);
  } else if (s.friction.any()) {
    std::printf(
        "  the position law on the pose scene (friction at the tip mu = %.2g, %.3g N s/m)\n",
        s.friction.mu, s.friction.viscous);
  }
  std::printf("  the tool's tilt from perpendicular: up to %.3g deg, %.3g deg at the end\n",
              sum.tilt_max * 180 / M_PI, sum.tilt_end * 180 / M_PI);
  std::printf(
      "  plant: the Panda holding a tool (panda_tool.urdf), tool point %.4g m along link 7's "
      "z, %.4g kg on link 7 in all, Gaz et al. friction; the law knows this model\n",
      setup.plant.kinematic_parameters()(0), setup.plant.dynamic_parameters()(60));
  std::printf("  envelope (22): %s\n",
              (s.pose ? setup.pose_envelope->report() : setup.envelope.report()).c_str());
  print_torque(sum.torque);
  std::printf(
      "  at t = %.3g s: |f_e| = %.4g N; at t = %.3g s (|qd| = %.2g%s): |f_e| = %.4g N, "
      "(26) predicts %.4g N (difference %.2g N)\n",
      s.settle, sum.settle_fe, s.duration, sum.qd_end, sum.qd_end < 1e-3 ? ", at rest" : "",
      sum.fe_end, sum.fe_star, std::abs(sum.fe_end - sum.fe_star));
  std::printf("  final x - x* = (%.3g, %.3g, %.3g) mm\n", 1e3 * (sum.x_end - sum.x_star)(0),
              1e3 * (sum.x_end - sum.x_star)(1), 1e3 * (sum.x_end - sum.x_star)(2));
  if (s.sliding()) {
    std::printf(
        "  while sliding: |f_e| >= %.4g N (contact %s), largest in-plane lag |x - x_d| = "
        "%.3g mm\n",
        sum.lift, sum.lift > 0 ? "kept" : "LOST", 1e3 * sum.lag);
  } else {
    std::printf("  largest increase of V (29) between samples: %.3g\n", sum.V_rise);
  }
  std::printf("  -> %s (%zu rows)\n", path.c_str(), sum.rows);
}

void run_impedance(const sc::PandaImpedanceScenario& s, const sc::PandaModels& models, Runner r,
                   const Paths& paths, const std::string& name) {
  const sc::PandaImpedanceSetup setup = sc::PandaImpedanceSetup::make(s, models);
  const std::string path = csv_path(paths, name, r);
  ictl::CsvWriter csv(path);
  const auto sum = sc::summarize_panda<sc::PandaImpedanceSummary>(
      s, setup,
      [&](auto&& observe) {
        if (s.pose) {
          run(r, setup.plant, *setup.pose_law, setup.wall, *setup.pose_circle, s.q0, s.duration,
              paths, observe);
        } else {
          run(r, setup.plant, setup.law, setup.wall, setup.circle, s.q0, s.duration, paths,
              observe);
        }
      },
      [&](const auto& ctrl, const auto& sig) {
        using Law = std::decay_t<decltype(sc::law_of(ctrl))>;
        const typename Law::State st = sig.controller_state.template head<Law::kStateSize>();
        auto& row = csv.begin_row();
        ictl::record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau, ctrl,
                             sig.controller_state);
        ictl::add_impedance_columns(row, sc::law_of(ctrl), sig.output, st,
                                    setup.plant.dynamic_parameters(),
                                    setup.plant.kinematic_parameters());
        ictl::add_pose_columns(row, setup.plant, sig.measurement, sig.reference);
        csv.end_row();
      });
  check_end(sum.end);
  csv.close();
  std::printf("%s%s: %.1f s, %s\n", name.c_str(), suffix(r), s.duration, describe(r));
  std::printf(
      "  the tool's tilt from its start orientation: up to %.3g deg, %.3g deg at the end%s\n",
      sum.tilt_max * 180 / M_PI, sum.tilt_end * 180 / M_PI,
      s.pose ? " (the pose law holds it)" : "");
  std::printf(
      "  plant: the Panda holding a %.3g m tool with a payload, %.4g kg on link 7 in all "
      "(panda_tool.urdf); the law knows the bare arm and a %.3g m tool\n",
      sum.tool_true, sum.mass_true, s.tool_guess);
  print_torque(sum.torque);
  std::printf("  last free-space turn: max |x_d - x| = %.3g mm, max |xi~| = %.3g mm\n",
              1e3 * sum.free_err, 1e3 * sum.xi_free);
  std::printf(
      "  last turn on the wall: max |x_d - x| = %.3g mm (the impedance yields), max |xi~| "
      "= %.3g mm, max |f_e| = %.3g N\n",
      1e3 * sum.contact_err, 1e3 * sum.xi_contact, sum.fe_max);
  std::printf("  %s\n", sum.growth.report().c_str());
  std::printf(
      "  tool length estimate (true %.4f m, guess %.4f): %.5f m after the free-space turns, "
      "down to %.4f on the wall, %.4f at the end\n",
      sum.tool_true, s.tool_guess, sum.tool_free, sum.tool_low, sum.tool_end);
  std::printf(
      "  link 7 mass estimate (true %.4g kg, guess %.4g): %.4g after the free-space turns, "
      "%.4g at the end\n",
      sum.mass_true, sum.mass_guess, sum.mass_free, sum.mass_end);
  std::printf("  M(q, theta_d^) not positive definite: %zu samples; J^ damped: %zu samples\n",
              sum.indefinite, sum.damped);
  std::printf("  -> %s (%zu rows)\n", path.c_str(), sum.rows);
}

}  // namespace

int main(int argc, char** argv) try {
  Paths paths;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--out" || a == "--urdf" || a == "--mjcf") && i + 1 < argc) {
      (a == "--out" ? paths.out : a == "--urdf" ? paths.urdf : paths.mjcf) = argv[++i];
    } else if (a == "-h" || a == "--help") {
      std::cout << "usage: ictl_reproduce_panda [--out DIR] [--urdf DIR] [--mjcf DIR] [all | "
                   "panda_stiffness_press | panda_stiffness_slide | panda_impedance_tool | "
                   "panda_stiffness_press_pose | panda_stiffness_slide_pose | "
                   "panda_impedance_tool_pose...]\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "ictl_reproduce_panda: unknown option " << a << " (--help)\n";
      return 2;
    } else {
      names.push_back(a);
    }
  }
  if (names.empty() || names == std::vector<std::string>{"all"}) {
    names = {"panda_stiffness_press",      "panda_stiffness_slide",
             "panda_impedance_tool",       "panda_stiffness_press_pose",
             "panda_stiffness_slide_pose", "panda_impedance_tool_pose"};
  }
  const sc::PandaModels models{
      ictl::urdf::load_chain(paths.urdf + "/panda.urdf", "panda_link0", "panda_link8"),
      ictl::urdf::load_chain(paths.urdf + "/panda_tool.urdf", "panda_link0", "panda_tool_tip")};
  std::vector<Runner> runners = {Runner::continuous, Runner::sampled};
#ifdef ICTL_HAVE_MUJOCO
  runners.push_back(Runner::mujoco);
#endif
  std::filesystem::create_directories(paths.out);
  for (const auto& n : names) {
    for (const Runner r : runners) {
      if (n == "panda_stiffness_press") {
        run_stiffness(sc::panda_stiffness_press(), models, r, paths, n);
      } else if (n == "panda_stiffness_slide") {
        run_stiffness(sc::panda_stiffness_slide(), models, r, paths, n);
      } else if (n == "panda_stiffness_press_pose" || n == "panda_stiffness_slide_pose") {
        const sc::PandaStiffnessScenario s = n == "panda_stiffness_press_pose"
                                                 ? sc::panda_stiffness_press_pose()
                                                 : sc::panda_stiffness_slide_pose();
        run_stiffness(s, models, r, paths, n);
        if (r == Runner::continuous) {  // the position law on the same scene, side by side
          sc::PandaStiffnessScenario position = s;
          position.pose = false;
          run_stiffness(position, models, r, paths, n + "_position_law");
        }
      } else if (n == "panda_impedance_tool") {
        run_impedance(sc::PandaImpedanceScenario(), models, r, paths, n);
      } else if (n == "panda_impedance_tool_pose") {
        run_impedance(sc::panda_impedance_tool_pose(), models, r, paths, n);
      } else {
        std::cerr << "ictl_reproduce_panda: unknown scenario " << n << "\n";
        return 2;
      }
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "ictl_reproduce_panda: " << e.what() << "\n";
  return 1;
}
