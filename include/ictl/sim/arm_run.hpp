// Either law on any arm, the way the scenarios run: the law in continuous time, or in a loop of a
// given period under a torque-rate limit, reading the arm through a sensor model; any environment
// and reference (SpaceEnvironment and SpaceReference choose them at run time); the contract's
// columns, the law's and the paper's Lyapunov function at every logged instant (record_arm_row);
// and a summary of the run (ArmSummary): the command against the limits, its rate and chatter,
// tracking, growth, contact force, the law's own figures. A MuJoCo plant runs the same through
// ictl::mujoco::run_arm (mujoco/arm_run.hpp). For analysis and simulation, not the real-time path.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "ictl/controllers/rate_limit.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/io/analysis_columns.hpp"
#include "ictl/io/record.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/run_report.hpp"
#include "ictl/sim/sampled.hpp"
#include "ictl/sim/simulate.hpp"

namespace ictl {

/// How run_arm runs a law on an arm. q0 and duration have no default: left unset, the run is
/// rejected naming them.
template <int N, int M = 3>
struct ArmRunSettings {
  using JointVector = Vector<double, N>;
  /// The start configuration [rad or m], at rest unless qd0 says otherwise.
  JointVector q0 = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());
  JointVector qd0 = JointVector::Zero();
  double duration = std::numeric_limits<double>::quiet_NaN();  ///< simulated time [s]
  /// 0: the law in continuous time with exact readings (the papers' analyses); > 0: a loop of
  /// this period (ictl::step, zero-order hold) under the rate limit, read through `sensor`, the
  /// command before the first tick being g(q0) (an arm already holding its start pose).
  double period = 0;
  double step = 1e-4;  ///< the plant's RK4 step [s] (a sampled run: period / round(period / step))
  /// What a sampled loop reads (the defaults: exact; sensor_settings() makes them of a few levels).
  SensorSettings<double, N, M> sensor;
  /// |du_i/dt| of a sampled run's command [N m/s or N/s]; infinity: none (2 T_i / period, which
  /// the command cannot exceed, stands in for it).
  JointVector rate_limit = JointVector::Constant(std::numeric_limits<double>::infinity());
  double log_period = 1e-3;       ///< observer period [s] (a sampled run: at least one period)
  double divergence_bound = 1e8;  ///< a state component beyond this ends the run as diverged

  bool sampled() const { return period > 0; }
  /// Plant steps per period of a sampled run.
  int substeps() const { return std::max(1, static_cast<int>(std::lround(period / step))); }

  /// \throws std::invalid_argument naming the setting and the violated condition
  void validate(const char* where) const {
    detail::require_all_finite(where, "q0 (the start configuration)", q0);
    detail::require_all_finite(where, "qd0", qd0);
    detail::require_positive(where, "duration", duration);
    detail::require_finite(where, "duration", duration);
    detail::require_non_negative(where, "period", period);
    detail::require_finite(where, "period", period);
    detail::require_positive(where, "step", step);
    detail::require_positive(where, "log_period", log_period);
    detail::require_positive(where, "divergence_bound", divergence_bound);
    for (int i = 0; i < N; ++i) {
      if (!(rate_limit(i) > 0)) {
        detail::fail(where, ": rate_limit[", i + 1, "] = ", rate_limit(i), " must be > 0");
      }
    }
    if (!sampled()) {
      if (sensor.any()) {
        detail::fail(where, ": a sensor model acts at control ticks: give a period");
      }
      if ((rate_limit.array() < std::numeric_limits<double>::infinity()).any()) {
        detail::fail(where, ": a rate limit acts at control ticks: give a period");
      }
    } else {
      if (!(step <= period)) {
        detail::fail(where, ": step = ", step, " must not exceed the period ", period);
      }
      SensorModel<double, N, M> check(sensor);  // rejects a negative or non-finite level
      static_cast<void>(check);
    }
  }
};

namespace detail {

template <class L, class = void>
struct is_stiffness_law : std::false_type {};
template <class L>
struct is_stiffness_law<L, std::void_t<decltype(std::declval<const L&>().proportional_action(
                               std::declval<typename L::TaskVector>()))>> : std::true_type {};

// The plant's true parameters where they fit the adaptive law's (V of (31) needs them).
template <class P, class L, class = void>
struct has_true_parameters : std::false_type {};
template <class P, class L>
struct has_true_parameters<
    P, L,
    std::enable_if_t<
        std::is_convertible_v<decltype(std::declval<const P&>().dynamic_parameters()),
                              typename L::DynParams> &&
        std::is_convertible_v<decltype(std::declval<const P&>().kinematic_parameters()),
                              typename L::KinParams>>> : std::true_type {};

template <class Law, class State>
decltype(auto) law_state(const State& s) {
  if constexpr (std::is_same_v<State, typename Law::State>) {
    return s;
  } else {
    return typename Law::State(s.template head<Law::kStateSize>());  // under a RateLimited
  }
}

// A plant with a tool frame (ChainModel's orientation(ws)).
template <class P, class = void>
struct has_orientation : std::false_type {};
template <class P>
struct has_orientation<
    P, std::void_t<decltype(std::declval<const P&>().orientation(std::declval<const P&>().workspace(
           std::declval<typename P::JointVector>())))>> : std::true_type {};

template <class Sig, class = void>
struct has_measured : std::false_type {};
template <class Sig>
struct has_measured<Sig, std::void_t<decltype(std::declval<const Sig&>().measured)>>
    : std::true_type {};

}  // namespace detail

/// One logged row of an arm run: the contract's and the controller's columns; the tool frame's
/// orientation qw..qz (a plant with one), and for a pose law its target qdw..qdz and the contact
/// moment me (CONVENTIONS "Pose tasks"; the law's eo is among its own columns); what the controller
/// read (qm, dqm, xm, fem) when a sensor model is on; then the law's: V of (29), fd of (26) and the
/// limits for the stiffness law, V of (31) with the plant's true parameters for the adaptive law.
template <class Row, class Controller, class Sig, class Environment, class Plant>
void record_arm_row(Row& row, const Controller& controller, const Sig& sig, const Environment& env,
                    const Plant& truth, bool sensor_on) {
  using Law = std::decay_t<decltype(law_of(controller))>;
  const Law& law = law_of(controller);
  record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau, controller,
                 sig.controller_state);
  if constexpr (detail::has_orientation<Plant>::value) {
    add_pose_columns(row, truth, sig.measurement, sig.reference);
  }
  if constexpr (detail::has_measured<Sig>::value) {
    if (sensor_on) {
      row.add("qm", sig.measured.q);
      row.add("dqm", sig.measured.qd);
      row.add("xm", sig.measured.x);
      row.add("fem", sig.measured.fe);
    }
  }
  if constexpr (detail::is_stiffness_law<Law>::value) {
    add_stiffness_columns(row, law, env, sig.measurement, sig.reference, sig.output,
                          law.torque_limits());
  } else if constexpr (detail::has_true_parameters<Plant, Law>::value) {
    add_impedance_columns(row, law, sig.output, detail::law_state<Law>(sig.controller_state),
                          truth.dynamic_parameters(), truth.kinematic_parameters());
  }
}

/// The summary of an arm run, accumulated sample by sample.
template <int N>
struct ArmSummary {
  using JointVector = Vector<double, N>;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  JointVector T = JointVector::Zero();                      ///< the law's torque limits
  JointVector peak = JointVector::Zero();                   ///< max |u_i| over the run
  double margin = std::numeric_limits<double>::infinity();  ///< min_i (T_i - |u_i|)
  int margin_joint = 0;                                     ///< where (1-based)
  std::size_t clipped = 0;  ///< samples whose command reached a limit
  TorqueRate<N> rate;
  /// |x_d - x| [m]: rms and max over the run, max over its last second, at the end
  double error_rms = 0, error_max = 0, error_tail = 0, error_end = 0;
  ErrorGrowth growth;  ///< of |xi~| (adaptive law) or |x_d - x| (stiffness law)
  /// |f_e| [N]: max, mean over the last second, at the end; |qd| at the end
  double fe_max = 0, fe_tail = 0, fe_end = 0, qd_end = 0;
  std::size_t rows = 0;
  std::size_t faults = 0;      ///< ticks the law reported an invalid input or non-finite value
  std::size_t damped = 0;      ///< ticks near a singularity (the damped inverse acted)
  std::size_t indefinite = 0;  ///< adaptive law: ticks with M0^ not positive definite
  /// Stiffness law: |f_e| at the equilibrium (26) for the last x_d, and |f_e + s_P(K_P xbar)|
  /// at the end (zero at rest on it).
  double fe_star = nan, residual = nan;
  /// Adaptive law: the estimates at the end.
  Eigen::VectorXd theta_d_end, theta_k_end;
  /// The tool's tilt (a plant with a tool frame) [rad]: the angle of its z axis from where it
  /// pointed at the start, max over the run, max over the last second, at the end; and a pose
  /// law's orientation error |e| (max, end).
  double tilt_max = nan, tilt_tail = nan, tilt_end = nan;
  double angle_max = nan, angle_end = nan;
  RunEnd end;

  ArmSummary(const JointVector& limits, double duration) : T(limits), duration_(duration) {
    growth.duration = duration;
  }

  template <class Controller, class Sig, class Environment>
  void add(const Controller& controller, const Sig& sig, const Environment& env) {
    using Law = std::decay_t<decltype(law_of(controller))>;
    const Law& law = law_of(controller);
    const JointVector& u = sig.output.u;
    ++rows;
    for (int i = 0; i < N; ++i) {
      peak(i) = std::max(peak(i), std::abs(u(i)));
      if (T(i) - std::abs(u(i)) < margin) {
        margin = T(i) - std::abs(u(i));
        margin_joint = i + 1;
      }
    }
    clipped += (u.cwiseAbs() - T).maxCoeff() >= 0;
    rate.add(sig.t, u);
    const double e = (sig.reference.x - sig.measurement.x).norm();
    sq_ += e * e;
    error_rms = std::sqrt(sq_ / static_cast<double>(rows));
    error_max = std::max(error_max, e);
    error_end = e;
    const bool tail = sig.t >= duration_ - 1.0 - 1e-9;
    if (tail) {
      error_tail = std::max(error_tail, e);
    }
    const double fe = sig.measurement.fe.norm();
    fe_max = std::max(fe_max, fe);
    fe_end = fe;
    if (tail) {
      fe_sum_ += fe;
      ++tail_rows_;
      fe_tail = fe_sum_ / static_cast<double>(tail_rows_);
    }
    qd_end = sig.measurement.qd.norm();
    faults += sig.output.status == ControlStatus::invalid_measurement ||
              sig.output.status == ControlStatus::non_finite ||
              sig.output.status == ControlStatus::invalid_period;
    damped += sig.output.status == ControlStatus::singular_jacobian;
    if constexpr (detail::is_pose_reference<std::decay_t<decltype(sig.reference)>>::value) {
      const double a = sig.output.e_R.norm();
      angle_max = std::isnan(angle_max) ? a : std::max(angle_max, a);
      angle_end = a;
    }
    if constexpr (detail::is_stiffness_law<Law>::value) {
      growth.name = "|x_d - x|";
      growth.add(sig.t, e);
      fe_star = env.force(sig.reference.x + law.equilibrium(env, sig.reference.x),
                          decltype(sig.reference.x)::Zero())
                    .norm();
      residual = (sig.measurement.fe + law.proportional_action(sig.output.xbar)).norm();
    } else {
      growth.add(sig.t, sig.output.xi.norm());
      indefinite += !sig.output.inertia_estimate_positive;
      const auto s = detail::law_state<Law>(sig.controller_state);
      theta_d_end = s.theta_d_hat();
      theta_k_end = s.theta_k_hat();
    }
  }

  /// The tool frame's orientation R at time t (run_arm passes the plant's at every sample).
  void orientation(double t, const Matrix<double, 3, 3>& R) {
    const Eigen::Vector3d z = R.col(2);
    if (std::isnan(tilt_max)) {
      z0_ = z;
      tilt_max = tilt_tail = 0;
    }
    const double a = std::atan2(z0_.cross(z).norm(), z0_.dot(z));
    tilt_max = std::max(tilt_max, a);
    tilt_end = a;
    if (t >= duration_ - 1.0 - 1e-9) {
      tilt_tail = std::max(tilt_tail, a);
    }
  }

  /// What ictl_tune-style output prints: one paragraph.
  std::string report() const {
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "%zu samples%s; smallest torque margin %.4g N m (joint %d), %zu at a limit; "
                  "|x_d - x| rms %.3g mm, last second max %.3g mm; |f_e| max %.4g N, last "
                  "second mean %.4g N",
                  rows, end.diverged ? " (DIVERGED)" : "", margin, margin_joint, clipped,
                  1e3 * error_rms, 1e3 * error_tail, fe_max, fe_tail);
    std::string r = buf;
    if (!std::isnan(fe_star)) {
      std::snprintf(buf, sizeof buf, "; (26) predicts %.4g N, residual at the end %.3g N", fe_star,
                    residual);
      r += buf;
    }
    if (!std::isnan(tilt_max)) {
      std::snprintf(buf, sizeof buf, "; the tool tilts up to %.3g deg (last second %.3g deg)",
                    tilt_max * 180 / M_PI, tilt_tail * 180 / M_PI);
      r += buf;
    }
    if (!std::isnan(angle_max)) {
      std::snprintf(buf, sizeof buf, "; |e| up to %.3g deg, %.3g deg at the end",
                    angle_max * 180 / M_PI, angle_end * 180 / M_PI);
      r += buf;
    }
    r += "; " + rate.report() + "; " + growth.report();
    if (end.diverged) {
      r += "; " + end.what;
    }
    return r;
  }

 private:
  double duration_;
  Eigen::Vector3d z0_ = Eigen::Vector3d::UnitZ();
  double sq_ = 0, fe_sum_ = 0;
  std::size_t tail_rows_ = 0;
};

namespace detail {

// The rate limit of a sampled run: the user's, or 2 T_i / period where none is given.
template <int N, int M>
Vector<double, N> effective_rate(const ArmRunSettings<N, M>& s, const Vector<double, N>& T) {
  Vector<double, N> r = s.rate_limit;
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(r(i))) {  // a law without a limit on joint i: no rate limit either
      r(i) = std::isfinite(T(i)) ? 2 * T(i) / s.period : std::numeric_limits<double>::max();
    }
  }
  return r;
}

template <int N, class Plant, class Sig>
void add_orientation(ArmSummary<N>& summary, const Plant& plant, const Sig& sig) {
  if constexpr (has_orientation<Plant>::value) {
    summary.orientation(sig.t, plant.orientation(plant.workspace(sig.measurement.q)));
  }
}

template <class S, class F>
void summarizing(S& summary, F&& run) {
  try {
    run();
  } catch (const SimulationDiverged& e) {
    summary.end.diverged = true;
    summary.end.t = e.time();
    summary.end.what = e.what();
  }
}

}  // namespace detail

/// Runs `law` on `plant` (the arm as it is: a model of the concept, possibly other than the law's
/// own) in `environment`, tracking `reference`, as `s` says, the law's torque limits clipped in the
/// plant. Calls observe(controller, signals) at every logged instant (the controller is the
/// rate-limited law in a sampled run; signals a ClosedLoop::Signals or an ictl::Sample, whose
/// fields are named alike).
/// \throws std::invalid_argument for invalid settings; SimulationDiverged when the state leaves the
///         divergence bound
template <class Plant, class Law, class Environment, class Reference, class Observe>
void run_arm_loop(const Plant& plant, const Law& law, const Environment& environment,
                  const Reference& reference, const ArmRunSettings<Law::N, Law::M>& s,
                  Observe&& observe) {
  constexpr int N = Law::N;
  s.validate("ictl::run_arm");
  const Vector<double, N>& T = law.torque_limits();
  auto go = [&](const auto& controller, auto&& simulate_loop) {
    using Loop = ClosedLoop<Plant, std::decay_t<decltype(controller)>, Environment, Reference>;
    typename Loop::Options lo;
    lo.torque_limit = T;
    const Loop loop(plant, controller, environment, reference, lo);
    simulate_loop(loop, loop.initial_state(s.q0, s.qd0));
  };
  if (!s.sampled()) {
    go(law, [&](const auto& loop, const auto& X0) {
      using State = std::decay_t<decltype(X0)>;
      SimulationSettings set;
      set.step = s.step;
      set.duration = s.duration;
      set.log_period = s.log_period;
      set.divergence_bound = s.divergence_bound;
      simulate(loop, X0, set,
               [&](double t, const State& X) { observe(loop.controller(), loop.signals(t, X)); });
    });
    return;
  }
  const Vector<double, N> g0 = plant.gravity(plant.workspace(s.q0)).cwiseMin(T).cwiseMax(-T);
  const RateLimited<Law> limited(law, detail::effective_rate(s, T), s.period, g0);
  go(limited, [&](const auto& loop, const auto& X0) {
    SampledSettings ss;
    ss.period = s.period;
    ss.substeps = s.substeps();
    ss.duration = s.duration;
    ss.log_period = std::max(s.log_period, s.period);
    simulate_sampled(loop, X0, ss, SensorModel<double, N, Law::M>(s.sensor),
                     [&](const auto& sample) { observe(loop.controller(), sample); });
  });
}

/// run_arm_loop with its summary, calling row_sink(controller, signals) at every logged instant
/// (e.g. record_arm_row into a table); a divergence ends the run and is reported in summary.end.
template <class Plant, class Law, class Environment, class Reference, class RowSink>
ArmSummary<Law::N> run_arm(const Plant& plant, const Law& law, const Environment& environment,
                           const Reference& reference, const ArmRunSettings<Law::N, Law::M>& s,
                           RowSink&& row_sink) {
  s.validate("ictl::run_arm");
  ArmSummary<Law::N> summary(law.torque_limits(), s.duration);
  detail::summarizing(summary, [&] {
    run_arm_loop(plant, law, environment, reference, s, [&](const auto& c, const auto& sig) {
      row_sink(c, sig);
      summary.add(c, sig, environment);
      detail::add_orientation(summary, plant, sig);
    });
  });
  return summary;
}

/// run_arm without columns.
template <class Plant, class Law, class Environment, class Reference>
ArmSummary<Law::N> run_arm(const Plant& plant, const Law& law, const Environment& environment,
                           const Reference& reference, const ArmRunSettings<Law::N, Law::M>& s) {
  return run_arm(plant, law, environment, reference, s, [](const auto&, const auto&) {});
}

}  // namespace ictl
