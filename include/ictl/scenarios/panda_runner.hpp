// The summaries of the Panda scenarios (what ictl_reproduce_panda prints and a sweep tabulates),
// accumulated sample by sample, and a run of either scenario in the library's simulator with its
// summary: one place for both, shared by the program and the Python module.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ictl/controllers/rate_limit.hpp"
#include "ictl/scenarios/panda.hpp"
#include "ictl/scenarios/runner.hpp"

namespace ictl::scenarios {

using ictl::law_of;

/// What every Panda run reports: the command against the limits and its rate.
struct PandaTorqueReport {
  using Vec7 = Vector<double, 7>;
  Vec7 T = chains::panda_torque_limits();
  Vec7 peak = Vec7::Zero();
  double margin = std::numeric_limits<double>::infinity();
  int margin_joint = 0;
  TorqueRate<7> rate;       ///< the largest rate and the chatter
  std::size_t clipped = 0;  ///< samples whose command reached a limit
  void add(double t, const Vec7& u) {
    for (int i = 0; i < 7; ++i) {
      peak(i) = std::max(peak(i), std::abs(u(i)));
      if (T(i) - std::abs(u(i)) < margin) {
        margin = T(i) - std::abs(u(i));
        margin_joint = i + 1;
      }
    }
    rate.add(t, u);
    clipped += (u.cwiseAbs() - T).maxCoeff() >= 0;
  }
};

/// The summary of a Panda [SS] run.
struct PandaStiffnessSummary {
  using Vec3 = Eigen::Vector3d;
  PandaTorqueReport torque;
  /// The design: the law's saturation bounds against (22) and the margin they guarantee,
  /// min_i (T_i - B_gi - B_n - B_Ji sqrt(sum (M_Pj + M_Dj)^2)).
  double demand = 0, u_M = 0, guaranteed_margin = 0;
  Vec3 M_P = Vec3::Zero(), M_D = Vec3::Zero();
  Vec3 x_star = Vec3::Zero();  ///< the equilibrium (26) for the held x_d
  double fe_star = 0;          ///< |f_e| there
  double settle_fe = 0, fe_end = 0, qd_end = 0;
  double lift = std::numeric_limits<double>::infinity();  ///< smallest |f_e| while sliding
  double lag = 0;     ///< largest in-plane |x - x_d| while sliding [m]
  double V_rise = 0;  ///< largest increase of V (29) between samples (press only)
  Vec3 x_end = Vec3::Zero();
  double error_tail = 0;  ///< largest |x - x*| over the last second (the arm at rest) [m]
  /// The tool's tilt: the angle of its axis from where it pointed at the start (perpendicular to
  /// the table) [rad], max over the run and at the end; the pose law holds it, the position law
  /// leaves it to the null-space term.
  double tilt_max = 0, tilt_end = 0;
  /// Static accuracy against the Panda's Coulomb friction where the arm ended: the free-space dead
  /// band per axis [m] and the residual bound [N].
  Vec3 dead_band_end = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3 residual_bound_end = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  std::size_t rows = 0;
  RunEnd end;

  /// The summary of the scenario's law: the pose law for a pose scenario (its position part's
  /// design, the rotational bound in the margin), the position law otherwise.
  PandaStiffnessSummary(const PandaStiffnessScenario& s, const PandaStiffnessSetup& setup)
      : s_(&s) {
    const bool pose = s.pose && setup.pose_law;
    const auto& d = pose ? setup.pose_law->design() : setup.law.design();
    demand = d.demand;
    u_M = d.u_M;
    const auto& B_g = setup.plant.gravity_bound();
    const auto& B_J = setup.plant.jacobian_bound();
    const double rotational = pose ? setup.pose_law->rotational_bound() : 0.0;
    guaranteed_margin =
        (torque.T - B_g - B_J * demand - Vector<double, 7>::Constant(s.null_bound + rotational))
            .minCoeff();
    const auto& envelope = pose ? setup.pose_envelope->position : setup.envelope;
    M_P = s.bound_scale * envelope.M_P;
    M_D = s.bound_scale * envelope.M_D;
    x_star = setup.x_press + (pose ? setup.pose_law->equilibrium(setup.table, setup.x_press)
                                   : setup.law.equilibrium(setup.table, setup.x_press));
    fe_star = setup.table.force(x_star, Vec3::Zero()).norm();
  }

  template <class Controller, class Sig>
  void add(const Controller& ctrl, const Sig& sig, const PandaStiffnessSetup& setup) {
    const auto& law = law_of(ctrl);
    ++rows;
    torque.add(sig.t, sig.output.u);
    const double fe = sig.measurement.fe.norm();
    const double V = law.lyapunov(sig.measurement, sig.reference, sig.output, setup.table);
    if (!s_->sliding() && !std::isnan(V_prev_)) {
      V_rise = std::max(V_rise, V - V_prev_);
    }
    V_prev_ = V;
    const double slide_end = s_->settle + 2 * s_->slide_time;
    if (sig.t >= s_->settle && sig.t <= slide_end && s_->sliding()) {
      lift = std::min(lift, fe);  // contact kept while sliding?
      lag = std::max(lag, (sig.measurement.x - sig.reference.x).template head<2>().norm());
    }
    if (std::abs(sig.t - s_->settle) < 5e-4) {
      settle_fe = fe;
    }
    fe_end = fe;
    qd_end = sig.measurement.qd.norm();
    x_end = sig.measurement.x;
    const Vec3 z = setup.plant.orientation(setup.plant.workspace(sig.measurement.q)).col(2);
    if (rows == 1) {
      z0_ = z;
    }
    tilt_end = std::atan2(z0_.cross(z).norm(), z0_.dot(z));
    tilt_max = std::max(tilt_max, tilt_end);
    if (sig.t >= s_->duration - 1.0) {
      error_tail = std::max(error_tail, (x_end - x_star).norm());
    }
    if (sig.t >= s_->duration - 1e-9) {
      const auto a = law.static_accuracy(sig.measurement.q);
      dead_band_end = a.position;
      residual_bound_end = a.force;
    }
  }

 private:
  const PandaStiffnessScenario* s_;
  double V_prev_ = std::numeric_limits<double>::quiet_NaN();
  Vec3 z0_ = Vec3::UnitZ();
};

/// The summary of a Panda [AI] run.
struct PandaImpedanceSummary {
  PandaTorqueReport torque;
  double tool_true = 0, mass_true = 0, mass_guess = 0;
  /// Tracking over the last free-space turn and the last turn on the wall [m]; |f_e| [N].
  double free_err = 0, contact_err = 0, xi_free = 0, xi_contact = 0, fe_max = 0;
  /// The tool length and link 7 mass estimates: after the free turns, lowest on the wall, at the
  /// end.
  double tool_free = 0, tool_low = std::numeric_limits<double>::infinity(), tool_end = 0;
  double mass_free = 0, mass_end = 0;
  /// The tool's tilt from its orientation at the start [rad], max and at the end (the pose law
  /// holds it; the position law leaves it to the posture term).
  double tilt_max = 0, tilt_end = 0;
  std::size_t rows = 0, indefinite = 0, damped = 0;
  ErrorGrowth growth;  ///< of |xi~|
  RunEnd end;

  PandaImpedanceSummary(const PandaImpedanceScenario& s, const PandaImpedanceSetup& setup)
      : s_(&s), flange_(setup.model.kinematic_parameters()(0)) {
    growth.duration = s.duration;
    tool_true = setup.plant.kinematic_parameters()(0) - flange_;
    mass_true = setup.plant.dynamic_parameters()(60);
    mass_guess = setup.model.dynamic_parameters()(60);
  }

  template <class Controller, class Sig>
  void add(const Controller& ctrl, const Sig& sig, const PandaImpedanceSetup& setup) {
    using Law = std::decay_t<decltype(law_of(ctrl))>;
    const typename Law::State st = sig.controller_state.template head<Law::kStateSize>();
    const Eigen::Vector3d z =
        setup.plant.orientation(setup.plant.workspace(sig.measurement.q)).col(2);
    if (rows == 0) {
      z0_ = z;
    }
    tilt_end = std::atan2(z0_.cross(z).norm(), z0_.dot(z));
    tilt_max = std::max(tilt_max, tilt_end);
    const double period = 2 * M_PI / s_->omega;
    ++rows;
    torque.add(sig.t, sig.output.u);
    const double e = (sig.reference.x - sig.measurement.x).norm();
    if (sig.t >= s_->t_shift - period && sig.t < s_->t_shift) {  // last free-space turn
      free_err = std::max(free_err, e);
      xi_free = std::max(xi_free, sig.output.xi.norm());
    }
    if (sig.t >= s_->duration - period) {  // last turn on the wall
      contact_err = std::max(contact_err, e);
      xi_contact = std::max(xi_contact, sig.output.xi.norm());
    }
    fe_max = std::max(fe_max, sig.measurement.fe.norm());
    growth.add(sig.t, sig.output.xi.norm());
    indefinite += !sig.output.inertia_estimate_positive;
    damped += sig.output.status == ControlStatus::singular_jacobian;
    tool_end = st.theta_k_hat()(0) - flange_;
    mass_end = st.theta_d_hat()(60);
    if (sig.t < s_->t_shift) {
      tool_free = tool_end;
      mass_free = mass_end;
    } else {
      tool_low = std::min(tool_low, tool_end);
    }
  }

 private:
  const PandaImpedanceScenario* s_;
  double flange_;
  Eigen::Vector3d z0_ = Eigen::Vector3d::UnitZ();
};

/// Runs a Panda scenario's setup through `runner` (a callable taking the observer(controller,
/// sig) of the run), calling row_sink(controller, sig) at every logged instant, and returns its
/// summary; a divergence is reported in summary.end rather than thrown.
template <class Summary, class Scenario, class Setup, class Runner, class RowSink>
Summary summarize_panda(const Scenario& s, const Setup& setup, Runner&& runner,
                        RowSink&& row_sink) {
  Summary summary(s, setup);
  try {
    runner([&](const auto& ctrl, const auto& sig) {
      row_sink(ctrl, sig);
      summary.add(ctrl, sig, setup);
    });
  } catch (const SimulationDiverged& e) {
    summary.end.diverged = true;
    summary.end.t = e.time();
    summary.end.what = e.what();
  }
  return summary;
}

/// One Panda [SS] run in the library's simulator (continuous, or 1 kHz with the rate limit read
/// through `sensor`), with its summary.
template <class RowSink>
PandaStiffnessSummary run_panda_stiffness(const PandaStiffnessScenario& s,
                                          const PandaStiffnessSetup& setup, PandaLoop kind,
                                          const SensorLevels& sensor, RowSink&& row_sink) {
  return summarize_panda<PandaStiffnessSummary>(
      s, setup,
      [&](auto&& observe) {
        run_panda(kind, setup.plant, setup.law, setup.table, setup.path, s.q0, s.duration, observe,
                  sensor_model<7, 3>(sensor));
      },
      row_sink);
}

/// The pose law of a pose scenario in the library's simulator, with its summary.
template <class RowSink>
PandaStiffnessSummary run_panda_stiffness_pose(const PandaStiffnessScenario& s,
                                               const PandaStiffnessSetup& setup, PandaLoop kind,
                                               const SensorLevels& sensor, RowSink&& row_sink) {
  if (!setup.pose_law) {
    ictl::detail::fail("ictl::scenarios::run_panda_stiffness_pose: ", s.name,
                       " is not a pose scenario");
  }
  return summarize_panda<PandaStiffnessSummary>(
      s, setup,
      [&](auto&& observe) {
        run_panda(kind, setup.plant, *setup.pose_law, setup.table, *setup.pose_path, s.q0,
                  s.duration, observe, sensor_model<7, 3>(sensor));
      },
      row_sink);
}

/// One Panda [AI] run in the library's simulator, with its summary.
template <class RowSink>
PandaImpedanceSummary run_panda_impedance(const PandaImpedanceScenario& s,
                                          const PandaImpedanceSetup& setup, PandaLoop kind,
                                          const SensorLevels& sensor, RowSink&& row_sink) {
  return summarize_panda<PandaImpedanceSummary>(
      s, setup,
      [&](auto&& observe) {
        if (s.pose) {
          run_panda(kind, setup.plant, *setup.pose_law, setup.wall, *setup.pose_circle, s.q0,
                    s.duration, observe, sensor_model<7, 3>(sensor));
        } else {
          run_panda(kind, setup.plant, setup.law, setup.wall, setup.circle, s.q0, s.duration,
                    observe, sensor_model<7, 3>(sensor));
        }
      },
      row_sink);
}

}  // namespace ictl::scenarios
