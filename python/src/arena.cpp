// The comparison of controllers (scenarios/arena.hpp) from Python: one run of a controller, a
// tuning and a scene on the library's plant or MuJoCo, its figures as a dict; ictl.arena
// (python/ictl/arena.py) runs the table and the stress map on the sweep engine.
#include "common.hpp"

#ifdef ICTL_HAVE_URDF
#include <algorithm>
#include <optional>

#include "ictl/scenarios/arena.hpp"
#include "ictl/urdf/load.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/arena.hpp"
#endif

namespace ictl::python {

namespace {

namespace sc = scenarios;

template <class E>
E by_name(const std::string& what, const std::string& name, const std::vector<E>& all,
          const char* (*namer)(E)) {
  for (const E e : all) {
    if (name == namer(e)) {
      return e;
    }
  }
  std::string known;
  for (const E e : all) {
    known += (known.empty() ? "" : ", ") + std::string(namer(e));
  }
  throw py::value_error(what + " must be one of " + known + ", got '" + name + "'");
}

py::dict figures_dict(const sc::ArenaFigures& f) {
  py::dict d;
  d["max_u_over_T"] = f.max_u_over_T;
  d["samples_at_limit"] = f.samples_at_limit;
  d["max_rate"] = f.max_rate;
  d["clip_fraction"] = f.clip_fraction;
  d["stop_events"] = f.stop_events;
  d["pose_rms"] = f.pose_rms;
  d["pose_max"] = f.pose_max;
  d["tilt_max"] = f.tilt_max;
  d["force_overshoot"] = f.force_overshoot;
  d["settling_time"] = f.settling_time;
  d["force_error"] = f.force_error;
  d["effort"] = f.effort;
  d["energy"] = f.energy;
  d["diverged"] = f.diverged;
  d["angle_max"] = f.angle_max;
  d["force_peak"] = f.force_peak;
  d["contact_speed"] = f.contact_speed;
  d["force_final"] = f.force_final;
  d["position_final"] = f.position_final;
  d["ticks"] = f.ticks;
  return d;
}

}  // namespace

void bind_arena(py::module_& m) {
  std::vector<std::string> scenes;
  for (const auto& s : sc::arena_scenes()) {
    scenes.push_back(s.name);
  }
  m.attr("arena_scene_names") = scenes;
  std::vector<std::string> controllers;
  for (const auto c : sc::arena_controllers()) {
    controllers.push_back(sc::arena_name(c));
  }
  m.attr("arena_controller_names") = controllers;
  m.def(
      "_arena_run",
      [](const std::string& scene, const std::string& controller, const std::string& tuning,
         const std::string& plant, std::optional<double> duration, double gain_scale,
         std::optional<double> step, const std::string& urdf_dir, const std::string& mjcf_dir) {
        std::optional<sc::ArenaScene> s;
        for (const auto& candidate : sc::arena_scenes()) {
          if (candidate.name == scene) {
            s = candidate;
          }
        }
        if (!s) {
          throw py::value_error("no arena scene '" + scene + "'");
        }
        const auto c = by_name<sc::ArenaController>("controller", controller,
                                                    sc::arena_controllers(), &sc::arena_name);
        const auto t = by_name<sc::ArenaTuning>(
            "tuning", tuning, {sc::ArenaTuning::defaults, sc::ArenaTuning::matched},
            &sc::arena_name);
        const auto tunings = sc::arena_tunings(c);
        if (std::find(tunings.begin(), tunings.end(), t) == tunings.end()) {
          throw py::value_error(controller + " runs with its own gains only: tuning='matched'");
        }
        if (duration) {
          if (!(*duration > 0)) {
            throw py::value_error("duration must be > 0");
          }
          s->duration = *duration;
        }
        if (!(gain_scale > 0) || !std::isfinite(gain_scale)) {
          throw py::value_error("gain_scale must be a finite number > 0");
        }
        sc::ArenaNominal n;
        n.gain_scale = gain_scale;
        if (step) {
          if (!(*step > 0) || !(*step <= 1)) {
            throw py::value_error("step must lie in (0, 1] m");
          }
          n.step_rotation *= *step / n.step;  // the orientation's step in proportion
          n.step = *step;
        }
        const sc::PandaModels& models = panda_models(urdf_dir);
        py::gil_scoped_release nogil;
        const sc::ArenaSetup setup = sc::ArenaSetup::make(*s, models, n);
        if (plant == "builtin") {
          return sc::run_arena(setup, c, t).figures;
        }
        if (plant == "mujoco") {
#ifdef ICTL_HAVE_MUJOCO
          mujoco::ArenaPlant p(mjcf_dir + "/panda_tool.xml", setup);
          return sc::run_arena(setup, c, t, p).figures;
#else
          throw py::value_error("this build has no MuJoCo: plant='builtin'");
#endif
        }
        throw py::value_error("plant must be 'builtin' or 'mujoco', got '" + plant + "'");
      },
      py::arg("scene"), py::arg("controller"), py::arg("tuning"), py::arg("plant"),
      py::arg("duration"), py::arg("gain_scale"), py::arg("step"), py::arg("urdf_dir"),
      py::arg("mjcf_dir"));
  // The figures as a dict (a separate step: the run releases the GIL, the dict needs it).
  py::class_<sc::ArenaFigures>(m, "_ArenaFigures").def("dict", &figures_dict);
}

}  // namespace ictl::python

#else

namespace ictl::python {
void bind_arena(py::module_& /*m*/) {}
}  // namespace ictl::python

#endif
