// Running a scenario from Python: the library's runner (scenarios/runner.hpp) with the GIL
// released, the columns gathered in a ColumnTable, the summary as a dict.
#pragma once

#include <string>
#include <utility>

#include "common.hpp"
#include "ictl/scenarios/runner.hpp"

namespace ictl::scenarios {
struct PandaStiffnessSummary;
struct PandaImpedanceSummary;
}  // namespace ictl::scenarios

namespace ictl::python {

/// A vector member of a scenario as a read/write numpy property (assign a whole vector, or a
/// scalar for every component; item assignment on the returned copy does not write back).
template <class C, class V>
void vec_property(py::class_<C>& cls, const char* name, V C::*member, const char* doc = "") {
  cls.def_property(
      name, [member](const C& c) { return to_numpy(c.*member); },
      [member, name](C& c, py::handle v) { c.*member = vec<V::RowsAtCompileTime>(v, name, true); },
      doc);
}

/// The figures of a run's summary (defined with each scenario's bindings).
py::dict summary_dict(const scenarios::ImpedanceSummary& s);
py::dict summary_dict(const scenarios::StiffnessSummary& s);
py::dict summary_dict(const scenarios::PandaStiffnessSummary& s);
py::dict summary_dict(const scenarios::PandaImpedanceSummary& s);

/// The figures of a summary and how the run ended, in one dict.
template <class Summary>
py::dict summary_with_end(const Summary& sum);

inline py::dict end_dict(const scenarios::RunEnd& e) {
  py::dict d;
  d["diverged"] = e.diverged;
  d["diverged_at"] = e.t;
  d["divergence"] = e.what;
  return d;
}

template <class Summary>
py::dict summary_with_end(const Summary& sum) {
  py::dict summary = summary_dict(sum);
  for (auto kv : end_dict(sum.end)) {
    summary[kv.first] = kv.second;
  }
  return summary;
}

/// Runs s as r says; returns (columns, summary) with the columns a dict of arrays (empty when
/// `columns` is false: a sweep needs only the summary).
template <class Scenario>
py::tuple run_paper_scenario(const Scenario& s, const scenarios::RunSettings& r, bool columns) {
  ColumnTable table;
  auto sum = [&] {
    py::gil_scoped_release nogil;
    if (columns) {
      return scenarios::run_summarized(s, r, [&](const auto& loop, const auto& sig) {
        scenarios::record_row(table.begin_row(), loop, sig, s, r);
        table.end_row();
      });
    }
    return scenarios::run_summarized(s, r, NoColumns{});
  }();
  return py::make_tuple(table.to_dict(), summary_with_end(sum));
}

inline scenarios::RunSettings run_settings(std::optional<double> period,
                                           const std::optional<scenarios::SensorLevels>& sensor) {
  scenarios::RunSettings r;
  if (period && !(*period > 0 && std::isfinite(*period))) {
    throw py::value_error("period = " + std::to_string(*period) + " must be > 0 (or None)");
  }
  r.period = period;
  if (sensor) {
    r.sensor = *sensor;
    if (!period) {
      throw py::value_error(
          "a sensor model acts at control ticks: give a period (e.g. period=1e-3)");
    }
  }
  return r;
}

}  // namespace ictl::python
