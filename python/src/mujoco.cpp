// MuJoCo from Python: chains from MJCF, and the paper scenarios with MuJoCo as the plant.
#include "ictl/mujoco/load.hpp"
#include "ictl/mujoco/scenarios.hpp"
#include "scenario_run.hpp"

namespace ictl::python {

namespace {

template <class Scenario>
py::tuple run_on_mujoco(const Scenario& given, const std::string& mjcf_dir, bool as_on_mujoco,
                        bool columns) {
  const Scenario s = as_on_mujoco ? mujoco::as_on_mujoco(given) : given;
  const scenarios::RunSettings exact;
  ColumnTable table;
  auto sum = [&] {
    py::gil_scoped_release nogil;
    return scenarios::summarize(
        s, [&](auto&& observe) { mujoco::run_scenario(s, mjcf_dir, observe); },
        [&](const auto& loop, const auto& sample) {
          if (columns) {
            scenarios::record_row(table.begin_row(), loop, sample, s, exact);
            table.end_row();
          }
        });
  }();
  return py::make_tuple(table.to_dict(), summary_with_end(sum));
}

}  // namespace

void bind_mujoco(py::module_& m) {
  m.def(
      "load_mjcf",
      [](const std::string& path, const std::string& base, const std::string& tip,
         py::handle tool) { return mujoco::load_chain(path, base, tip, vec<3>(tool, "tool")); },
      py::arg("path"), py::arg("base"), py::arg("tip"),
      py::arg("tool") = std::vector<double>{0, 0, 0},
      "The chain of an MJCF file from body `base` to body or site `tip` (tool point `tool` in "
      "the tip body's frame)");
  m.def(
      "_run_mujoco",
      [](const scenarios::ImpedanceScenario& s, const std::string& dir, bool as_on, bool columns) {
        return run_on_mujoco(s, dir, as_on, columns);
      },
      py::arg("scenario"), py::arg("mjcf_dir"), py::arg("as_on_mujoco") = true,
      py::arg("columns") = true);
  m.def(
      "_run_mujoco",
      [](const scenarios::StiffnessScenario& s, const std::string& dir, bool as_on, bool columns) {
        return run_on_mujoco(s, dir, as_on, columns);
      },
      py::arg("scenario"), py::arg("mjcf_dir"), py::arg("as_on_mujoco") = true,
      py::arg("columns") = true);
}

}  // namespace ictl::python
