// The Panda scenarios (scenarios/panda.hpp) as mutable Python objects, and their runs in the
// library's simulator (continuous, or the 1 kHz loop with the torque-rate limit and a sensor).
#include "common.hpp"

#ifdef ICTL_HAVE_URDF
#include <map>
#include <mutex>

#include "ictl/io/analysis_columns.hpp"
#include "ictl/scenarios/panda_runner.hpp"
#include "ictl/urdf/load.hpp"
#include "scenario_run.hpp"

namespace ictl::python {

namespace sc = scenarios;

// The arm and the arm with its tool, loaded once per directory (common.hpp; the arena's runs use
// it too).
const sc::PandaModels& panda_models(const std::string& urdf_dir) {
  static std::mutex mutex;
  static std::map<std::string, sc::PandaModels> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(urdf_dir);
  if (it == cache.end()) {
    it = cache
             .emplace(urdf_dir, sc::PandaModels{urdf::load_chain(urdf_dir + "/panda.urdf",
                                                                 "panda_link0", "panda_link8"),
                                                urdf::load_chain(urdf_dir + "/panda_tool.urdf",
                                                                 "panda_link0", "panda_tool_tip")})
             .first;
  }
  return it->second;
}

namespace {

sc::PandaLoop loop_of(const std::string& loop, const std::optional<sc::SensorLevels>& sensor) {
  if (loop == "continuous") {
    if (sensor) {
      throw py::value_error("a sensor model acts at control ticks: use loop='sampled'");
    }
    return sc::PandaLoop::continuous;
  }
  if (loop == "sampled") {
    return sc::PandaLoop::sampled;
  }
  throw py::value_error("loop must be 'continuous' or 'sampled', got '" + loop + "'");
}

py::dict torque_dict(const sc::PandaTorqueReport& t, py::dict d) {
  d["u_peak"] = to_numpy(t.peak);
  d["margin"] = t.margin;
  d["margin_joint"] = t.margin_joint;
  d["torque_rate"] = t.rate.worst;
  d["torque_rate_joint"] = t.rate.joint;
  d["chatter_fraction"] = t.rate.chatter_fraction();
  d["chatter_joint"] = t.rate.chatter_joint();
  d["clipped"] = t.clipped;
  return d;
}

}  // namespace

py::dict summary_dict(const sc::PandaStiffnessSummary& s) {
  py::dict d;
  d["rows"] = s.rows;
  d["demand"] = s.demand;
  d["u_M"] = s.u_M;
  d["guaranteed_margin"] = s.guaranteed_margin;
  d["M_P"] = to_numpy(s.M_P);
  d["M_D"] = to_numpy(s.M_D);
  d["fe_star"] = s.fe_star;
  d["settle_fe"] = s.settle_fe;
  d["fe_end"] = s.fe_end;
  d["qd_end"] = s.qd_end;
  d["lift"] = s.lift;
  d["lag"] = s.lag;
  d["V_rise"] = s.V_rise;
  d["error_end"] = (s.x_end - s.x_star).norm();
  d["error_tail"] = s.error_tail;
  d["dead_band_end"] = to_numpy(s.dead_band_end);
  d["residual_bound_end"] = to_numpy(s.residual_bound_end);
  return torque_dict(s.torque, d);
}

py::dict summary_dict(const sc::PandaImpedanceSummary& s) {
  py::dict d;
  d["rows"] = s.rows;
  d["tool_true"] = s.tool_true;
  d["mass_true"] = s.mass_true;
  d["free_error"] = s.free_err;
  d["contact_error"] = s.contact_err;
  d["xi_free"] = s.xi_free;
  d["xi_contact"] = s.xi_contact;
  d["error_growth"] = s.growth.factor();
  d["fe_max"] = s.fe_max;
  d["tool_free"] = s.tool_free;
  d["tool_low"] = s.tool_low;
  d["tool_end"] = s.tool_end;
  d["mass_free"] = s.mass_free;
  d["mass_end"] = s.mass_end;
  d["indefinite"] = s.indefinite;
  d["damped"] = s.damped;
  return torque_dict(s.torque, d);
}

void bind_panda(py::module_& m) {
  using S = sc::PandaStiffnessScenario;
  py::class_<S> c(m, "PandaStiffnessScenario",
                  "[SS] on the Panda holding a tool: press on a table (and slide)");
  c.def_readwrite("name", &S::name);
  vec_property(c, "q0", &S::q0, "initial joint position [rad]");
  c.def_readwrite("drop", &S::drop, "table below the tool point at q0 [m]");
  c.def_readwrite("depth", &S::depth, "x_d below the table's surface [m]");
  c.def_readwrite("k_e", &S::k_e, "table stiffness [N/m]");
  vec_property(c, "slide", &S::slide, "x_d's slide along the table [m]");
  c.def_readwrite("settle", &S::settle);
  c.def_readwrite("slide_time", &S::slide_time);
  c.def_readwrite("hold", &S::hold);
  vec_property(c, "weights", &S::weights, "the envelope's weights per task axis");
  c.def_readwrite("split", &S::split, "share of M_D in M_P + M_D");
  c.def_readwrite("epsilon", &S::epsilon, "relative margin of the envelope");
  vec_property(c, "K_P", &S::K_P, "diagonal of K_P [N/m]");
  vec_property(c, "K_D", &S::K_D, "diagonal of K_D [N s/m]");
  c.def_readwrite("null_damping", &S::null_damping);
  c.def_readwrite("null_bound", &S::null_bound);
  c.def_readwrite("bound_scale", &S::bound_scale, "M_P, M_D as a fraction of the envelope's");
  c.def_readwrite("duration", &S::duration, "[s]");
  c.def("copy", [](const S& s) { return s; });
  c.def("__copy__", [](const S& s) { return s; });
  c.def("__deepcopy__", [](const S& s, py::dict) { return s; });
  c.def("__repr__", [](const S& s) { return "<ictl.PandaStiffnessScenario " + s.name + ">"; });

  using I = sc::PandaImpedanceScenario;
  py::class_<I> ci(m, "PandaImpedanceScenario",
                   "[AI] on the Panda with an unknown tool and payload: circles, then a wall");
  ci.def_readwrite("name", &I::name);
  vec_property(ci, "q0", &I::q0);
  for (auto [name, member] : std::initializer_list<std::pair<const char*, double I::*>>{
           {"tool_guess", &I::tool_guess},
           {"radius", &I::radius},
           {"omega", &I::omega},
           {"t_shift", &I::t_shift},
           {"ramp", &I::ramp},
           {"shift", &I::shift},
           {"wall_gap", &I::wall_gap},
           {"k_e", &I::k_e},
           {"duration", &I::duration},
           {"M_d", &I::M_d},
           {"B_d", &I::B_d},
           {"K_d", &I::K_d},
           {"K_D", &I::K_D},
           {"K_P", &I::K_P},
           {"Gamma_k", &I::Gamma_k},
           {"Lambda_k", &I::Lambda_k},
           {"lambda_", &I::lambda},
           {"lambda_a", &I::lambda_a},
           {"gamma", &I::gamma},
           {"payload_mass", &I::payload_mass},
           {"payload_reach", &I::payload_reach},
           {"posture_stiffness", &I::posture_stiffness},
           {"posture_damping", &I::posture_damping}}) {
    ci.def_readwrite(name, member);
  }
  ci.def("copy", [](const I& s) { return s; });
  ci.def("__copy__", [](const I& s) { return s; });
  ci.def("__deepcopy__", [](const I& s, py::dict) { return s; });
  ci.def("__repr__", [](const I& s) { return "<ictl.PandaImpedanceScenario " + s.name + ">"; });

  m.def("panda_stiffness_press", &sc::panda_stiffness_press);
  m.def("panda_stiffness_slide", &sc::panda_stiffness_slide);
  m.def("panda_impedance_tool", [] { return sc::PandaImpedanceScenario(); });

  m.def(
      "_run",
      [](const S& s, const std::string& loop, std::optional<sc::SensorLevels> sensor, bool columns,
         const std::string& urdf_dir) {
        const auto kind = loop_of(loop, sensor);
        const auto setup = sc::PandaStiffnessSetup::make(s, panda_models(urdf_dir));
        const sc::SensorLevels levels = sensor ? *sensor : sc::SensorLevels{};
        const auto T = chains::panda_torque_limits();
        ColumnTable table;
        auto sum = [&] {
          py::gil_scoped_release nogil;
          return sc::run_panda_stiffness(
              s, setup, kind, levels, [&](const auto& ctrl, const auto& sig) {
                if (columns) {
                  auto& row = table.begin_row();
                  record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau,
                                 ctrl, sig.controller_state);
                  add_stiffness_columns(row, sc::law_of(ctrl), setup.table, sig.measurement,
                                        sig.reference, sig.output, T);
                  table.end_row();
                }
              });
        }();
        return py::make_tuple(table.to_dict(), summary_with_end(sum));
      },
      py::arg("scenario"), py::arg("loop") = "sampled", py::arg("sensor") = py::none(),
      py::arg("columns") = true, py::arg("urdf_dir"));
  m.def(
      "_run",
      [](const I& s, const std::string& loop, std::optional<sc::SensorLevels> sensor, bool columns,
         const std::string& urdf_dir) {
        const auto kind = loop_of(loop, sensor);
        const auto setup = sc::PandaImpedanceSetup::make(s, panda_models(urdf_dir));
        const sc::SensorLevels levels = sensor ? *sensor : sc::SensorLevels{};
        ColumnTable table;
        auto sum = [&] {
          py::gil_scoped_release nogil;
          return sc::run_panda_impedance(
              s, setup, kind, levels, [&](const auto& ctrl, const auto& sig) {
                if (columns) {
                  using Law = std::decay_t<decltype(sc::law_of(ctrl))>;
                  const typename Law::State st =
                      sig.controller_state.template head<Law::kStateSize>();
                  auto& row = table.begin_row();
                  record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau,
                                 ctrl, sig.controller_state);
                  add_impedance_columns(row, sc::law_of(ctrl), sig.output, st,
                                        setup.plant.dynamic_parameters(),
                                        setup.plant.kinematic_parameters());
                  table.end_row();
                }
              });
        }();
        return py::make_tuple(table.to_dict(), summary_with_end(sum));
      },
      py::arg("scenario"), py::arg("loop") = "sampled", py::arg("sensor") = py::none(),
      py::arg("columns") = true, py::arg("urdf_dir"));
}

}  // namespace ictl::python

#else

namespace ictl::python {
void bind_panda(py::module_&) {}  // the Panda's models are read with urdfdom
}  // namespace ictl::python

#endif
