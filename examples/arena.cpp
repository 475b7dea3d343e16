// The comparison (docs/comparison.md): every controller of scenarios/arena.hpp (both laws of the
// library and the four baselines, each with its published and its matched gains) on every scene,
// behind the Franka robot interface, on the library's plant and on MuJoCo. Writes
//
//   <out>/arena.csv               one row per controller, tuning, scene and plant (CONVENTIONS.md)
//   <out>/arena_chart.csv         the figures of the chart (scripts/plots/arena_chart.gp)
//   <out>/arena_trace_<scene>.csv the step's and the impacts' time traces of every controller
//                                 (the library's plant): t, then per run its position error [m],
//                                 orientation error [rad], normal force [N], max |u_i| / T_i and
//                                 largest |du_i| / 1 ms [N m/s]
//
// and prints the table. No control math lives here.
//
//   ictl_arena [--out DIR] [--urdf DIR] [--mjcf DIR] [--duration S] [--builtin-only] [SCENE...]
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ictl/scenarios/arena.hpp"
#include "ictl/urdf/load.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/arena.hpp"
#endif

namespace {

namespace sc = ictl::scenarios;

struct Job {
  sc::ArenaScene scene;
  sc::ArenaController controller;
  sc::ArenaTuning tuning;
  sc::ArenaPlant plant;
  bool trace = false;
  sc::ArenaResult result;
};

bool traced(const std::string& scene) {
  return scene == "step" || scene == "impact_025" || scene == "impact_050";
}

std::string number(double v) {
  if (!std::isfinite(v)) {
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  }
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void write_table(const std::string& path, const std::vector<Job>& jobs) {
  std::ofstream f(path);
  f << "controller,tuning,scene,plant,max_u_over_T,samples_at_limit,max_rate,clip_fraction,"
       "stop_events,pose_rms,pose_max,tilt_max,force_overshoot,settling_time,force_error,effort,"
       "energy,diverged,angle_max,force_peak,contact_speed,force_final,position_final,ticks\n";
  for (const Job& j : jobs) {
    const sc::ArenaFigures& r = j.result.figures;
    f << sc::arena_name(j.controller) << ',' << sc::arena_name(j.tuning) << ',' << j.scene.name
      << ',' << sc::arena_name(j.plant) << ',' << number(r.max_u_over_T) << ','
      << r.samples_at_limit << ',' << number(r.max_rate) << ',' << number(r.clip_fraction) << ','
      << r.stop_events << ',' << number(r.pose_rms) << ',' << number(r.pose_max) << ','
      << number(r.tilt_max) << ',' << number(r.force_overshoot) << ',' << number(r.settling_time)
      << ',' << number(r.force_error) << ',' << number(r.effort) << ',' << number(r.energy) << ','
      << (r.diverged ? 1 : 0) << ',' << number(r.angle_max) << ',' << number(r.force_peak) << ','
      << number(r.contact_speed) << ',' << number(r.force_final) << ',' << number(r.position_final)
      << ',' << r.ticks << '\n';
  }
}

void write_trace(const std::string& path, const std::vector<const Job*>& runs) {
  std::ofstream f(path);
  f << "t";
  for (const Job* j : runs) {
    const std::string p =
        std::string(sc::arena_name(j->controller)) + "_" + sc::arena_name(j->tuning);
    f << ',' << p << "_pos," << p << "_ang," << p << "_force," << p << "_uT," << p << "_rate";
  }
  f << '\n';
  std::size_t n = 0;
  for (const Job* j : runs) {
    n = std::max(n, j->result.trace.size());
  }
  for (std::size_t k = 0; k < n; ++k) {
    f << number(runs.front()->result.trace[std::min(k, runs.front()->result.trace.size() - 1)].t);
    for (const Job* j : runs) {
      const auto& tr = j->result.trace;
      if (k < tr.size()) {
        f << ',' << number(tr[k].position_error) << ',' << number(tr[k].angle_error) << ','
          << number(tr[k].force) << ',' << number(tr[k].u_over_T) << ',' << number(tr[k].rate);
      } else {
        f << ",nan,nan,nan,nan,nan";  // a run that ended early
      }
    }
    f << '\n';
  }
}

// The chart's table: per controller and tuning (the library's plant), the figures of
// scripts/plots/arena_chart.gp; empty cells for scenes not run.
void write_chart(const std::string& path, const std::vector<Job>& jobs) {
  struct Column {
    const char* scene;
    const char* name;
    double (*get)(const sc::ArenaFigures&);
  };
  const std::vector<Column> columns = {
      {"step", "step_max_u_over_T", [](const sc::ArenaFigures& r) { return r.max_u_over_T; }},
      {"step", "step_stop_events",
       [](const sc::ArenaFigures& r) { return static_cast<double>(r.stop_events); }},
      {"impact_050", "impact_050_force_peak",
       [](const sc::ArenaFigures& r) { return r.force_peak; }},
      {"tracking", "tracking_pose_rms", [](const sc::ArenaFigures& r) { return r.pose_rms; }},
      {"payload", "payload_pose_rms", [](const sc::ArenaFigures& r) { return r.pose_rms; }},
      {"press_high", "press_high_force_error",
       [](const sc::ArenaFigures& r) { return r.force_error; }}};
  std::ofstream f(path);
  f << "run";
  for (const Column& c : columns) {
    f << ',' << c.name;
  }
  f << '\n';
  for (const sc::ArenaController c : sc::arena_controllers()) {
    for (const sc::ArenaTuning t : sc::arena_tunings(c)) {
      f << sc::arena_name(c)
        << (sc::is_library_law(c)            ? ""
            : t == sc::ArenaTuning::defaults ? " (defaults)"
                                             : " (matched)");
      for (const Column& col : columns) {
        f << ',';
        for (const Job& j : jobs) {
          if (j.controller == c && j.tuning == t && j.plant == sc::ArenaPlant::builtin &&
              j.scene.name == col.scene) {
            f << number(col.get(j.result.figures));
          }
        }
      }
      f << '\n';
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "results", urdf = ICTL_URDF_DIR, mjcf = ICTL_MJCF_DIR;
  double duration = 0;
  bool builtin_only = false;
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "ictl_arena: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out") {
      out = value();
    } else if (a == "--urdf") {
      urdf = value();
    } else if (a == "--mjcf") {
      mjcf = value();
    } else if (a == "--duration") {
      duration = std::stod(value());
    } else if (a == "--builtin-only") {
      builtin_only = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << "ictl_arena [--out DIR] [--urdf DIR] [--mjcf DIR] [--duration S] "
                   "[--builtin-only] [SCENE...]\n";
      return 0;
    } else {
      only.push_back(a);
    }
  }
  try {
    const sc::PandaModels models{
        ictl::urdf::load_chain(urdf + "/panda.urdf", "panda_link0", "panda_link8"),
        ictl::urdf::load_chain(urdf + "/panda_tool.urdf", "panda_link0", "panda_tool_tip")};
    std::vector<sc::ArenaPlant> plants = {sc::ArenaPlant::builtin};
#ifdef ICTL_HAVE_MUJOCO
    if (!builtin_only) {
      plants.push_back(sc::ArenaPlant::mujoco);
    }
#endif
    std::vector<Job> jobs;
    for (sc::ArenaScene s : sc::arena_scenes()) {
      if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) {
        continue;
      }
      if (duration > 0) {
        s.duration = std::min(s.duration, duration);
      }
      for (const sc::ArenaPlant p : plants) {
        for (const sc::ArenaController c : sc::arena_controllers()) {
          for (const sc::ArenaTuning t : sc::arena_tunings(c)) {
            jobs.push_back({s, c, t, p, p == sc::ArenaPlant::builtin && traced(s.name), {}});
          }
        }
      }
    }
    // Two workers (the machine's cores); each run is independent.
    std::atomic<std::size_t> next{0};
    std::mutex failed_mutex;
    std::string failed;
    auto work = [&] {
      for (std::size_t k = next++; k < jobs.size(); k = next++) {
        Job& j = jobs[k];
        try {
          const sc::ArenaSetup setup = sc::ArenaSetup::make(j.scene, models);
          if (j.plant == sc::ArenaPlant::builtin) {
            j.result = sc::run_arena(setup, j.controller, j.tuning, j.trace);
          } else {
#ifdef ICTL_HAVE_MUJOCO
            ictl::mujoco::ArenaPlant plant(mjcf + "/panda_tool.xml", setup);
            j.result = sc::run_arena(setup, j.controller, j.tuning, plant, false);
#endif
          }
        } catch (const std::exception& e) {
          const std::lock_guard<std::mutex> lock(failed_mutex);
          failed = j.scene.name + " / " + sc::arena_name(j.controller) + ": " + e.what();
        }
      }
    };
    std::thread other(work);
    work();
    other.join();
    if (!failed.empty()) {
      std::cerr << "ictl_arena: " << failed << "\n";
      return 1;
    }
    std::filesystem::create_directories(out);
    write_table(out + "/arena.csv", jobs);
    write_chart(out + "/arena_chart.csv", jobs);
    for (const sc::ArenaScene& s : sc::arena_scenes()) {
      std::vector<const Job*> runs;
      for (const Job& j : jobs) {
        if (j.trace && j.scene.name == s.name) {
          runs.push_back(&j);
        }
      }
      if (!runs.empty()) {
        write_trace(out + "/arena_trace_" + s.name + ".csv", runs);
      }
    }
    std::printf("%-11s %-16s %-8s %-7s %9s %6s %9s %6s %6s %8s %8s %7s %8s %7s %7s\n", "scene",
                "controller", "tuning", "plant", "max|u|/T", "at T", "max rate", "clip", "stops",
                "pose rms", "pose max", "tilt", "overshoot", "settle", "f err");
    for (const Job& j : jobs) {
      const sc::ArenaFigures& r = j.result.figures;
      std::printf(
          "%-11s %-16s %-8s %-7s %9.3g %6ld %9.4g %6.3f %6ld %8.3g %8.3g %7.3g %8.3g%% %7.3g "
          "%7.3g%s\n",
          j.scene.name.c_str(), sc::arena_name(j.controller), sc::arena_name(j.tuning),
          sc::arena_name(j.plant), r.max_u_over_T, r.samples_at_limit, r.max_rate, r.clip_fraction,
          r.stop_events, r.pose_rms, r.pose_max, r.tilt_max, r.force_overshoot, r.settling_time,
          r.force_error, r.diverged ? " DIVERGED" : "");
    }
    std::printf("\n%zu runs; arena.csv and the traces in %s\n", jobs.size(), out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "ictl_arena: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
