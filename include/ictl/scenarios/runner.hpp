// Running a paper scenario the way ictl_reproduce and the Python module do: in its continuous
// formulation or in a fixed-period loop read through a sensor model; the columns each logged
// instant writes (the output contract's, the controller's, the paper's Lyapunov function); and the
// summary of a run (what ictl_reproduce prints and a sweep tabulates). One place for all three, so
// a run from Python is the run of the C++ program.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "ictl/io/analysis_columns.hpp"
#include "ictl/io/record.hpp"
#include "ictl/models/inverse_kinematics.hpp"
#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/run_report.hpp"
#include "ictl/sim/sampled.hpp"
#include "ictl/sim/simulate.hpp"

namespace ictl::scenarios {

using ictl::sensor_model;
using ictl::SensorLevels;

/// How a scenario runs: continuous (period unset), or in a loop of `period` with the plant
/// integrated at the scenario's step, read through `sensor`.
struct RunSettings {
  std::optional<double> period;
  SensorLevels sensor;
};

/// Runs scenario s (an ImpedanceScenario or a StiffnessScenario) as `r` says, calling
/// observe(loop, sig) at every logged instant (1 ms); sig is a ClosedLoop::Signals or an
/// ictl::Sample, which name their fields alike.
/// \throws SimulationDiverged when the state leaves the divergence bound
template <class Scenario, class Observe>
void run_scenario(const Scenario& s, const RunSettings& r, Observe&& observe) {
  if (!r.period) {
    run(s, observe);
    return;
  }
  with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    SampledSettings ss;
    ss.period = *r.period;
    ss.substeps = std::max(1, static_cast<int>(std::lround(*r.period / s.step)));
    ss.duration = s.duration;
    ss.log_period = std::max(1e-3, *r.period);
    const auto sensor = sensor_model<Loop::N, Loop::M>(r.sensor);
    simulate_sampled(loop, X0, ss, sensor, [&](const auto& sample) { observe(loop, sample); });
  });
}

namespace detail {

template <class Loop, class Sig>
constexpr bool is_sample =
    std::is_same_v<Sig, Sample<std::decay_t<decltype(std::declval<const Loop&>().controller())>>>;

// The contract's and the controller's columns, then what the controller read (qm, dqm, xm, fem)
// when a sensor model is on.
template <class Row, class Loop, class Sig>
void record_common(Row& row, const Loop& loop, const Sig& sig, const RunSettings& r) {
  record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau, loop.controller(),
                 sig.controller_state);
  if constexpr (is_sample<Loop, Sig>) {
    if (r.sensor.any()) {
      row.add("qm", sig.measured.q);
      row.add("dqm", sig.measured.qd);
      row.add("xm", sig.measured.x);
      row.add("fem", sig.measured.fe);
    }
  }
}

}  // namespace detail

/// One logged row of an [AI] run: the common columns and V of (31) with the plant's true
/// parameters.
template <class Row, class Loop, class Sig>
void record_row(Row& row, const Loop& loop, const Sig& sig, const ImpedanceScenario&,
                const RunSettings& r) {
  detail::record_common(row, loop, sig, r);
  add_impedance_columns(row, loop.controller(), sig.output, sig.controller_state,
                        loop.plant().dynamic_parameters(), loop.plant().kinematic_parameters());
}

/// One logged row of an [SS] run: the common columns, V of (29), fd (the contact force at the
/// equilibrium (26) for the current x_d, the desired force of Figs. 2 and 5) and the limits T_i.
template <class Row, class Loop, class Sig>
void record_row(Row& row, const Loop& loop, const Sig& sig, const StiffnessScenario& s,
                const RunSettings& r) {
  detail::record_common(row, loop, sig, r);
  add_stiffness_columns(row, loop.controller(), loop.environment(), sig.measurement, sig.reference,
                        sig.output, s.T);
}

using ictl::ErrorGrowth;
using ictl::TorqueRate;

using ictl::RunEnd;

/// The summary of an [AI] run, accumulated sample by sample.
struct ImpedanceSummary {
  double tail_start = 0;            ///< the window of the tracking figures: the last second
  double xi_tail = 0, xt_tail = 0;  ///< max |xi~|, max |x_d - x| in that window [m]
  double xt_rms = 0;                ///< rms |x_d - x| over the whole run [m]
  Vector<double, 2> u_peak = Vector<double, 2>::Zero(), tau_peak = Vector<double, 2>::Zero();
  TorqueRate<2> rate;
  double fe_min = std::numeric_limits<double>::infinity(), fe_max = 0;  ///< |f_e| for t >= 1 s
  double V0 = 0, Vend = 0;
  std::size_t contact = 0, rows = 0, faults = 0, damped = 0, indefinite = 0;
  Vector<double, 5> theta_d = Vector<double, 5>::Zero();
  Vector<double, 2> theta_k = Vector<double, 2>::Zero();
  ErrorGrowth growth;
  RunEnd end;

  explicit ImpedanceSummary(const ImpedanceScenario& s) : tail_start(s.duration - 1.0) {
    growth.duration = s.duration;
  }

  template <class Loop, class Sig>
  void add(const Loop& loop, const Sig& sig) {
    const double V = loop.controller().lyapunov(sig.output, sig.controller_state,
                                                loop.plant().dynamic_parameters(),
                                                loop.plant().kinematic_parameters());
    ++rows;
    if (sig.t == 0) {
      V0 = V;
    }
    Vend = V;
    rate.add(sig.t, sig.output.u);
    u_peak = u_peak.cwiseMax(sig.output.u.cwiseAbs());
    tau_peak = tau_peak.cwiseMax(sig.tau.cwiseAbs());
    damped += sig.output.status == ControlStatus::singular_jacobian;
    indefinite += !sig.output.inertia_estimate_positive;
    faults += sig.output.status == ControlStatus::invalid_measurement ||
              sig.output.status == ControlStatus::non_finite ||
              sig.output.status == ControlStatus::invalid_period;
    const double fe = sig.measurement.fe.norm();
    contact += fe > 0;
    if (sig.t >= 1.0) {  // after the initial transient
      fe_min = std::min(fe_min, fe);
      fe_max = std::max(fe_max, fe);
    }
    const double e = (sig.reference.x - sig.measurement.x).norm();
    sq_ += e * e;
    xt_rms = std::sqrt(sq_ / static_cast<double>(rows));
    if (sig.t >= tail_start) {
      xi_tail = std::max(xi_tail, sig.output.xi.norm());
      xt_tail = std::max(xt_tail, e);
    }
    growth.add(sig.t, sig.output.xi.norm());
    theta_d = sig.controller_state.theta_d_hat();
    theta_k = sig.controller_state.theta_k_hat();
  }

 private:
  double sq_ = 0;
};

/// The summary of an [SS] run, accumulated sample by sample.
struct StiffnessSummary {
  using Vec3 = Eigen::Vector3d;
  Vec3 T, peak = Vec3::Zero(), xbar_end = Vec3::Zero(), fe_end = Vec3::Zero();
  double margin = std::numeric_limits<double>::infinity();  ///< min_i (T_i - |u_i|) over the run
  TorqueRate<3> rate;
  double V_rise = 0;  ///< largest increase of V between samples (set points only)
  double fe_max = 0, qd_end = 0;
  double residual = 0;  ///< |f_e + s_P(K_P xbar)| at the last sample: (26) at rest
  /// |f_e + s_P(K_P xbar)| and |qd| when x_d reaches its last waypoint (tracking scenarios)
  double moving_residual = std::numeric_limits<double>::quiet_NaN();
  double moving_qd = std::numeric_limits<double>::quiet_NaN();
  std::size_t rows = 0, faults = 0;
  std::string design;  ///< the design check's report
  double design_u_M = 0, design_demand = 0;
  /// Static accuracy against Coulomb friction at x_d's configuration (from q(0)) and where the arm
  /// ended: the free-space dead band per axis [m]
  std::optional<Vec3> dead_band_at_target;
  Vec3 dead_band_at_end = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  std::string accuracy_at_target, accuracy_at_end;
  RunEnd end;

  explicit StiffnessSummary(const StiffnessScenario& s) : T(s.T), s_(&s) {}

  template <class Loop, class Sig>
  void add(const Loop& loop, const Sig& sig) {
    const auto& ctrl = loop.controller();
    const double V = ctrl.lyapunov(sig.measurement, sig.reference, sig.output, loop.environment());
    if (rows++ == 0) {
      design = ctrl.design().report();
      design_u_M = ctrl.design().u_M;
      design_demand = ctrl.design().demand;
      const auto q_d = inverse_kinematics(loop.plant(), s_->desired, sig.measurement.q);
      if (q_d) {
        const auto a = ctrl.static_accuracy(*q_d);
        dead_band_at_target = a.position;
        accuracy_at_target = a.report();
      } else {
        accuracy_at_target = "x_d out of reach";
      }
    }
    rate.add(sig.t, sig.output.u);
    peak = peak.cwiseMax(sig.output.u.cwiseAbs());
    margin = std::min(margin, (T - sig.output.u.cwiseAbs()).minCoeff());
    if (!std::isnan(V_prev_) && !s_->tracking()) {
      V_rise = std::max(V_rise, V - V_prev_);
    }
    V_prev_ = V;
    fe_max = std::max(fe_max, sig.measurement.fe.norm());
    faults += sig.output.status == ControlStatus::invalid_measurement ||
              sig.output.status == ControlStatus::non_finite ||
              sig.output.status == ControlStatus::invalid_period;
    xbar_end = sig.output.xbar;
    fe_end = sig.measurement.fe;
    qd_end = sig.measurement.qd.norm();
    residual = (sig.measurement.fe + ctrl.proportional_action(sig.output.xbar)).norm();
    if (s_->tracking() && std::abs(sig.t - s_->path_end()) < 1e-9) {
      moving_residual = residual;
      moving_qd = qd_end;
    }
    if (sig.t >= s_->duration - 1e-9) {  // the last sample: where the arm ended
      const auto a = ctrl.static_accuracy(sig.measurement.q);
      dead_band_at_end = a.position;
      accuracy_at_end = a.report();
    }
  }

 private:
  const StiffnessScenario* s_;
  double V_prev_ = std::numeric_limits<double>::quiet_NaN();
};

template <class S>
struct SummaryOf;
template <>
struct SummaryOf<ImpedanceScenario> {
  using type = ImpedanceSummary;
};
template <>
struct SummaryOf<StiffnessScenario> {
  using type = StiffnessSummary;
};

/// Runs scenario s through `runner` (a callable taking the observer(loop, sig) of the run),
/// calling row_sink(loop, sig) at every logged instant (for the columns), and returns its
/// summary; a divergence ends the run and is reported in summary.end rather than thrown, so a
/// sweep tabulates it.
template <class Scenario, class Runner, class RowSink>
typename SummaryOf<Scenario>::type summarize(const Scenario& s, Runner&& runner,
                                             RowSink&& row_sink) {
  typename SummaryOf<Scenario>::type summary(s);
  try {
    runner([&](const auto& loop, const auto& sig) {
      row_sink(loop, sig);
      summary.add(loop, sig);
    });
  } catch (const SimulationDiverged& e) {
    summary.end.diverged = true;
    summary.end.t = e.time();
    summary.end.what = e.what();
  }
  return summary;
}

/// summarize() of the library's own simulation of s as `r` says.
template <class Scenario, class RowSink>
typename SummaryOf<Scenario>::type run_summarized(const Scenario& s, const RunSettings& r,
                                                  RowSink&& row_sink) {
  return summarize(
      s, [&](auto&& observe) { run_scenario(s, r, observe); }, row_sink);
}

}  // namespace ictl::scenarios
