// Runs the paper scenarios and writes <out>/<scenario>.csv per the output contract, then prints a
// short summary of each run. No control math lives here: it picks a scenario, runs it, logs it.
//
//   ictl_reproduce [OPTION...] [all | SCENARIO...]     (ictl_reproduce --help lists the options)
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "analysis_columns.hpp"
#include "ictl/io/csv.hpp"
#include "ictl/models/inverse_kinematics.hpp"
#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/sampled.hpp"

namespace {

struct Options {
  std::string out = "results";
  std::string suffix;
  std::optional<double> step;
  std::optional<double> duration;
  std::optional<bool> clip;
  bool no_friction = false;
  bool no_coulomb = false;
  std::optional<ictl::StiffnessForm> form;
  std::optional<double> ring_phase;
  std::optional<std::string> potential;
  std::optional<Eigen::Vector3d> kp, kd;
  bool chain = false;  // [SS]: the robots as generic chains
  // The fixed-period loop and its sensor model.
  std::optional<double> period;
  std::optional<Eigen::Vector4d> noise;  // standard deviations on q, qd, x, f_e
  double encoder = 0, fe_bias = 0;
  int delay = 0;
  std::uint64_t seed = 1;
  bool sensor() const { return noise || encoder > 0 || fe_bias != 0 || delay > 0; }
  // "_1khz" for a 1 ms loop (the output contract), "" for the continuous formulation.
  std::string rate() const {
    if (!period) {
      return "";
    }
    const double hz = 1.0 / *period;
    char buf[32];
    if (std::abs(hz / 1000.0 - std::round(hz / 1000.0)) < 1e-9) {
      std::snprintf(buf, sizeof buf, "_%.0fkhz", hz / 1000.0);
    } else {
      std::snprintf(buf, sizeof buf, "_%.0fhz", hz);
    }
    return buf;
  }
};

// The sensor model of the options for a robot of N joints and M task coordinates.
template <int N, int M>
ictl::SensorModel<double, N, M> sensor_model(const Options& o) {
  ictl::SensorSettings<double, N, M> s;
  if (o.noise) {
    s.q_noise.setConstant((*o.noise)(0));
    s.qd_noise.setConstant((*o.noise)(1));
    s.x_noise.setConstant((*o.noise)(2));
    s.fe_noise.setConstant((*o.noise)(3));
  }
  s.q_resolution.setConstant(o.encoder);
  s.fe_bias.setConstant(o.fe_bias);
  s.delay = o.delay;
  s.seed = o.seed;
  return ictl::SensorModel<double, N, M>(s);
}

// Runs scenario s in the continuous formulation, or with --period in a fixed-period loop read
// through the sensor model, and calls observe(loop, sig) at every logged instant; sig is a
// ClosedLoop::Signals or an ictl::Sample, which name their fields alike.
template <class Scenario, class Observe>
void run_scenario(const Scenario& s, const Options& o, Observe&& observe) {
  if (!o.period) {
    ictl::scenarios::run(s, observe);
    return;
  }
  ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    ictl::SampledSettings ss;
    ss.period = *o.period;
    ss.substeps = std::max(1, static_cast<int>(std::lround(*o.period / s.step)));
    ss.duration = s.duration;
    ss.log_period = std::max(1e-3, *o.period);
    const auto sensor = sensor_model<Loop::N, Loop::M>(o);
    ictl::simulate_sampled(loop, X0, ss, sensor,
                           [&](const auto& sample) { observe(loop, sample); });
  });
}

// The contract's columns and the controller's, then what the controller read when a sensor model
// is on (qm, dqm, xm, fem).
template <class Row, class Loop, class Sig>
void record(Row& row, const Loop& loop, const Sig& sig, const Options& o) {
  ictl::record_columns(row, sig.t, sig.measurement, sig.reference, sig.output, sig.tau,
                       loop.controller(), sig.controller_state);
  if constexpr (std::is_same_v<Sig, ictl::Sample<std::decay_t<decltype(loop.controller())>>>) {
    if (o.sensor()) {
      row.add("qm", sig.measured.q);
      row.add("dqm", sig.measured.qd);
      row.add("xm", sig.measured.x);
      row.add("fem", sig.measured.fe);
    }
  }
}

// The largest |du_i/dt| between consecutive logged samples (1 ms apart), and at which joint.
template <int N>
struct TorqueRate {
  Eigen::Matrix<double, N, 1> last = Eigen::Matrix<double, N, 1>::Zero();
  double t_last = NAN, worst = 0;
  int joint = 0;
  void add(double t, const Eigen::Matrix<double, N, 1>& u) {
    if (!std::isnan(t_last) && t > t_last) {
      for (int i = 0; i < N; ++i) {
        const double r = std::abs(u(i) - last(i)) / (t - t_last);
        if (r > worst) {
          worst = r;
          joint = i + 1;
        }
      }
    }
    last = u;
    t_last = t;
  }
  void print() const {
    std::printf("  largest |du_i/dt| between 1 ms samples: %.4g N m/s (joint %d)\n", worst, joint);
  }
};

// What the run was: integration or loop period, and the sensor model.
std::string run_kind(double step, const Options& o) {
  char buf[256];
  if (!o.period) {
    std::snprintf(buf, sizeof buf, "at h = %g s", step);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "in a %g s loop (%s), plant RK4 at %g s", *o.period,
                o.rate().substr(1).c_str(),
                *o.period / std::max(1L, std::lround(*o.period / step)));
  std::string k = buf;
  if (o.sensor()) {
    std::snprintf(buf, sizeof buf,
                  ", sensor: noise sd (q %g, qd %g, x %g, f_e %g), encoder %g, f_e bias %g, delay "
                  "%d, seed %llu",
                  o.noise ? (*o.noise)(0) : 0.0, o.noise ? (*o.noise)(1) : 0.0,
                  o.noise ? (*o.noise)(2) : 0.0, o.noise ? (*o.noise)(3) : 0.0, o.encoder,
                  o.fe_bias, o.delay, static_cast<unsigned long long>(o.seed));
    k += buf;
  }
  return k;
}

constexpr const char* kUsage = R"(usage: ictl_reproduce [OPTION...] [all | SCENARIO...]

  --out DIR             where the CSV files go (default: results)
  --suffix S            appended to each file name: <scenario>S.csv
  --step H              integration step [s] (default: the scenario's)
  --duration T          simulated time [s] (default: the scenario's)
  --clip | --no-clip    [AI]: apply the torque limits (150, 15) N m to the command, or not (default)
  --no-friction         [AI]: no friction in the plant
  --no-coulomb          no Coulomb friction in the plant (the viscous part stays)
  --ring-phase RAD      [AI] Test 2: phase of the circle (41) (0 as printed)
  --potential pd|tanh   [AI]: the PD potential (34) (default) or Tanh(P)D (Remark 1)
  --form sp-sd|spd      [SS]: the SP-SD form (20)-(22) (default) or SPD (23)-(24)
  --chain               [SS]: the robot as an ictl::ChainModel from its bodies instead of its
                        closed form; writes <scenario>_chain.csv
  --kp KX,KY,KZ         [SS]: the diagonal of K_P instead of the scenario's
  --kd KX,KY,KZ         [SS]: the diagonal of K_D instead of the scenario's
  --period DT           run in a fixed-period loop of period DT [s] (ictl::step, zero-order hold,
                        the plant integrated at the scenario's step); writes <scenario>_1khz.csv
                        for 1e-3 (the rate in the name)
 sensor model (a fixed-period loop; 1 kHz unless --period is given):
  --noise Q,QD,X,FE     standard deviations of Gaussian noise on q, qd, x, f_e
  --encoder RES         q rounded to multiples of RES (encoder resolution) [rad or m]
  --fe-bias B           constant offset of the force sensor on every axis [N]
  --delay K             readings K control periods late
  --seed S              seed of the noise (default 1)
  -h, --help            this text

Scenarios: impedance_t1_lissajous impedance_t2_ring impedance_t2_ring_phased
           stiffness_t1_rotradi stiffness_t1_scara stiffness_t2_rotradi stiffness_t2_scara
           stiffness_t3a_rotradi stiffness_t3b_rotradi (all, the default, runs every one)
)";

[[noreturn]] void usage(const char* msg) {
  std::cerr << "ictl_reproduce: " << msg << "\n" << kUsage;
  std::exit(2);
}

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    usage((flag + " needs a finite number").c_str());
  }
  return v;
}

// "a,b,c": three finite numbers.
Eigen::Vector3d triple(const std::string& flag, const char* text) {
  Eigen::Vector3d v;
  const char* p = text;
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v(i) = std::strtod(p, &end);
    const char want = i < 2 ? ',' : '\0';
    if (end == p || *end != want || !std::isfinite(v(i))) {
      usage((flag + " needs three finite numbers, e.g. 1550,1550,1250").c_str());
    }
    p = end + 1;
  }
  return v;
}

void apply(const Options& o, ictl::scenarios::ImpedanceScenario& s) {
  if (o.step) {
    s.step = *o.step;
  }
  if (o.duration) {
    s.duration = *o.duration;
  }
  if (o.clip) {
    s.clip_torque = *o.clip;
  }
  if (o.no_friction) {
    s.friction = false;
  }
  if (o.no_coulomb) {
    s.coulomb_friction = false;
  }
  if (o.ring_phase && s.path == ictl::scenarios::ImpedanceScenario::Path::ring) {
    s.phase = *o.ring_phase;
  }
  if (o.potential) {
    s.potential = *o.potential == "tanh" ? ictl::scenarios::ImpedanceScenario::PotentialKind::tanh
                                         : ictl::scenarios::ImpedanceScenario::PotentialKind::pd;
  }
}

// Runs one impedance scenario, writes its CSV and prints its summary.
void run_impedance(ictl::scenarios::ImpedanceScenario s, const Options& o) {
  apply(o, s);
  const std::string path =
      (std::filesystem::path(o.out) / (s.name + o.rate() + o.suffix + ".csv")).string();
  ictl::CsvWriter csv(path);

  const double tail_start = s.duration - 1.0;  // summary window: the last second
  double xi_tail = 0, xt_tail = 0, u_peak1 = 0, u_peak2 = 0, tau_peak1 = 0, tau_peak2 = 0;
  TorqueRate<2> rate;
  double fe_min = INFINITY, fe_max = 0, V0 = 0, Vend = 0;
  std::size_t contact = 0, rows = 0, faults = 0, damped = 0, indefinite = 0;
  ictl::Vector<double, 5> thd{};
  ictl::Vector<double, 2> thk{};

  run_scenario(s, o, [&](const auto& loop, const auto& sig) {
    const double V = loop.controller().lyapunov(sig.output, sig.controller_state,
                                                loop.plant().dynamic_parameters(),
                                                loop.plant().kinematic_parameters());
    auto& row = csv.begin_row();
    record(row, loop, sig, o);
    ictl_examples::add_impedance_columns(row, loop.controller(), sig.output, sig.controller_state,
                                         loop.plant().dynamic_parameters(),
                                         loop.plant().kinematic_parameters());
    csv.end_row();

    ++rows;
    if (sig.t == 0) {
      V0 = V;
    }
    Vend = V;
    rate.add(sig.t, sig.output.u);
    u_peak1 = std::max(u_peak1, std::abs(sig.output.u(0)));
    u_peak2 = std::max(u_peak2, std::abs(sig.output.u(1)));
    tau_peak1 = std::max(tau_peak1, std::abs(sig.tau(0)));
    tau_peak2 = std::max(tau_peak2, std::abs(sig.tau(1)));
    damped += sig.output.status == ictl::ControlStatus::singular_jacobian;
    indefinite += !sig.output.inertia_estimate_positive;
    faults += sig.output.status == ictl::ControlStatus::invalid_measurement ||
              sig.output.status == ictl::ControlStatus::non_finite;
    const double fe = sig.measurement.fe.norm();
    if (fe > 0) {
      ++contact;
    }
    if (sig.t >= 1.0) {  // after the initial transient
      fe_min = std::min(fe_min, fe);
      fe_max = std::max(fe_max, fe);
    }
    if (sig.t >= tail_start) {
      xi_tail = std::max(xi_tail, sig.output.xi.norm());
      xt_tail = std::max(xt_tail, (sig.reference.x - sig.measurement.x).norm());
    }
    thd = sig.controller_state.theta_d_hat();
    thk = sig.controller_state.theta_k_hat();
  });
  csv.close();

  std::printf(
      "%s%s%s: %.1f s %s, %s, friction %s, torque %s\n", s.name.c_str(), o.rate().c_str(),
      o.suffix.c_str(), s.duration, run_kind(s.step, o).c_str(),
      s.potential == ictl::scenarios::ImpedanceScenario::PotentialKind::pd ? "PD" : "Tanh(P)D",
      s.friction ? "on" : "off", s.clip_torque ? "clipped at (150, 15) N m" : "not clipped");
  std::printf("  last 1 s: max |xi~| = %.3g m, max |x_d - x| = %.3g m\n", xi_tail, xt_tail);
  std::printf("  peak |u| = (%.4g, %.4g) N m, peak |tau| = (%.4g, %.4g) N m\n", u_peak1, u_peak2,
              tau_peak1, tau_peak2);
  rate.print();
  std::printf("  final theta_k^ = (%.4f, %.4f) m [true 0.45, 0.45]\n", thk(0), thk(1));
  std::printf("  final theta_d^ = (%.4f, %.4f, %.4f, %.3f, %.4f)\n", thd(0), thd(1), thd(2), thd(3),
              thd(4));
  std::printf("  V(0) = %.4g, V(end) = %.4g\n", V0, Vend);
  if (s.path == ictl::scenarios::ImpedanceScenario::Path::ring) {
    std::printf("  contact in %.1f%% of samples; |f_e| for t >= 1 s in [%.3g, %.3g] N\n",
                100.0 * static_cast<double>(contact) / static_cast<double>(rows), fe_min, fe_max);
  }
  if (damped) {
    std::printf("  J^ near singular (damped inverse): %zu samples\n", damped);
  }
  if (faults) {
    std::printf("  controller faults (safe command, state held): %zu samples\n", faults);
  }
  std::printf("  M(q, theta_d^) not positive definite: %zu samples%s\n", indefinite,
              indefinite ? " (the estimates stopped being physical)" : "");
  std::printf("  -> %s (%zu rows)\n", path.c_str(), rows);
}

void apply(const Options& o, ictl::scenarios::StiffnessScenario& s) {
  if (o.kp) {
    s.K_P = *o.kp;
  }
  if (o.kd) {
    s.K_D = *o.kd;
  }
  if (o.step) {
    s.step = *o.step;
  }
  if (o.duration) {
    s.duration = *o.duration;
  }
  if (o.no_coulomb) {
    s.coulomb_friction = false;
  }
  if (o.form) {
    s.form = *o.form;
  }
  s.chain = o.chain;
}

// |det J| of ROTRADI over the q2-q3 plane at q1 = -5 deg, for [SS] Fig. 11.
void write_singularity_map(const std::string& path) {
  ictl::CsvWriter csv(path);
  const ictl::Rotradi<double> arm;
  for (int i = 0; i <= 180; ++i) {
    for (int j = 0; j <= 180; ++j) {
      const double q2 = -M_PI + 2 * M_PI * i / 180.0, q3 = -M_PI + 2 * M_PI * j / 180.0;
      auto& row = csv.begin_row();
      row.add("q2", q2);
      row.add("q3", q3);
      row.add("detJ",
              arm.jacobian(arm.workspace(Eigen::Vector3d(-5 * M_PI / 180, q2, q3))).determinant());
      csv.end_row();
    }
  }
  csv.close();
}

// Runs one stiffness scenario, writes its CSV (with V of (29)) and prints its summary.
void run_stiffness(ictl::scenarios::StiffnessScenario s, const Options& o) {
  apply(o, s);
  const std::string path = (std::filesystem::path(o.out) /
                            (s.name + (s.chain ? "_chain" : "") + o.rate() + o.suffix + ".csv"))
                               .string();
  ictl::CsvWriter csv(path);
  Eigen::Vector3d peak = Eigen::Vector3d::Zero(), xbar_end = Eigen::Vector3d::Zero(),
                  fe_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  double margin = INFINITY, V_rise = 0, V_prev = NAN, fe_max = 0, qd_end = 0;
  TorqueRate<3> rate;
  double moving_residual = NAN, moving_qd = NAN;
  std::size_t rows = 0, faults = 0;
  std::string design, accuracy_at_target, accuracy_at_end;

  run_scenario(s, o, [&](const auto& loop, const auto& sig) {
    const auto& ctrl = loop.controller();
    const auto& env = loop.environment();
    const double V = ctrl.lyapunov(sig.measurement, sig.reference, sig.output, env);  // (29)
    auto& row = csv.begin_row();
    record(row, loop, sig, o);
    ictl_examples::add_stiffness_columns(row, ctrl, env, sig.measurement, sig.reference, sig.output,
                                         s.T);
    csv.end_row();

    ++rows;
    if (design.empty()) {
      design = ctrl.design().report();
      // The dead band at x_d's configuration (the prediction), reached from q(0).
      const auto q_d = ictl::inverse_kinematics(loop.plant(), s.desired, sig.measurement.q);
      accuracy_at_target =
          q_d ? ctrl.static_accuracy(*q_d).report() : std::string("x_d out of reach");
    }
    accuracy_at_end = ctrl.static_accuracy(sig.measurement.q).report();
    rate.add(sig.t, sig.output.u);
    for (int i = 0; i < 3; ++i) {
      peak(i) = std::max(peak(i), std::abs(sig.output.u(i)));
      margin = std::min(margin, s.T(i) - std::abs(sig.output.u(i)));
    }
    if (!std::isnan(V_prev) && !s.tracking()) {
      V_rise = std::max(V_rise, V - V_prev);
    }
    V_prev = V;
    fe_max = std::max(fe_max, sig.measurement.fe.norm());
    faults += sig.output.status == ictl::ControlStatus::invalid_measurement ||
              sig.output.status == ictl::ControlStatus::non_finite;
    xbar_end = sig.output.xbar;
    fe_end = sig.measurement.fe;
    qd_end = sig.measurement.qd.norm();
    residual = sig.measurement.fe + ctrl.proportional_action(sig.output.xbar);  // (26) at rest
    if (s.tracking() && std::abs(sig.t - s.path_end()) < 1e-9) {
      moving_residual = residual.norm();
      moving_qd = qd_end;
    }
  });
  csv.close();

  std::printf("%s%s%s%s: %.1f s %s, %s%s\n", s.name.c_str(), s.chain ? "_chain" : "",
              o.rate().c_str(), o.suffix.c_str(), s.duration, run_kind(s.step, o).c_str(),
              s.form == ictl::StiffnessForm::sp_sd ? "SP-SD" : "SPD",
              s.chain ? ", the robot as a generic chain" : "");
  std::printf("  design: %s%s\n", design.c_str(),
              s.rule == ictl::DesignRule::remark2 ? " [scenario opts into Remark 2]" : "");
  std::printf("  at x_d, %s\n", accuracy_at_target.c_str());
  std::printf(
      "  peak |u| = (%.4g, %.4g, %.4g) against T = (%.4g, %.4g, %.4g): smallest margin %.4g, %s\n",
      peak(0), peak(1), peak(2), s.T(0), s.T(1), s.T(2), margin,
      margin > 0 ? "the actuators never saturate" : "THE ACTUATORS SATURATE");
  rate.print();
  std::printf(
      "  final x - x_d = (%.4g, %.4g, %.4g) m, f_e = (%.4g, %.4g, %.4g) N (max |f_e| %.4g N)\n",
      xbar_end(0), xbar_end(1), xbar_end(2), fe_end(0), fe_end(1), fe_end(2), fe_max);
  if (!std::isnan(moving_residual)) {
    std::printf(
        "  at the last waypoint (t = %.4g s, |qd| = %.3g, still moving): |f_e + s_P(K_P xbar)| = "
        "%.3g N, the damping of the moving arm, not an equilibrium error\n",
        s.path_end(), moving_qd, moving_residual);
  }
  std::printf(
      "  at t = %.4g s (|qd| = %.3g%s): |f_e + s_P(K_P xbar)| = %.3g N (equilibrium (26))\n",
      s.duration, qd_end, qd_end < 1e-3 ? ", at rest" : ", NOT at rest", residual.norm());
  std::printf("  where the arm ended, %s\n", accuracy_at_end.c_str());
  if (!s.tracking()) {
    std::printf("  largest increase of V between samples: %.3g\n", V_rise);
  }
  if (faults) {
    std::printf("  controller faults (safe command, state held): %zu samples\n", faults);
  }
  std::printf("  -> %s (%zu rows)\n", path.c_str(), rows);
  if (s.name == "stiffness_t3a_rotradi") {
    const std::string map =
        (std::filesystem::path(o.out) / "stiffness_t3a_rotradi_singularity.csv").string();
    write_singularity_map(map);
    std::printf("  -> %s (|det J| over q2, q3 for Fig. 11)\n", map.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        usage((a + " needs a value").c_str());
      }
      return argv[++i];
    };
    if (a == "--out") {
      o.out = value();
    } else if (a == "--suffix") {
      o.suffix = value();
    } else if (a == "--step") {
      o.step = number(a, value());
    } else if (a == "--duration") {
      o.duration = number(a, value());
    } else if (a == "--clip") {
      o.clip = true;
    } else if (a == "--no-clip") {
      o.clip = false;
    } else if (a == "--no-friction") {
      o.no_friction = true;
    } else if (a == "--no-coulomb") {
      o.no_coulomb = true;
    } else if (a == "--form") {
      const std::string f = value();
      if (f != "sp-sd" && f != "spd") {
        usage("--form is sp-sd or spd");
      }
      o.form = f == "spd" ? ictl::StiffnessForm::spd : ictl::StiffnessForm::sp_sd;
    } else if (a == "--ring-phase") {
      o.ring_phase = number(a, value());
    } else if (a == "--potential") {
      o.potential = value();
      if (*o.potential != "pd" && *o.potential != "tanh") {
        usage("--potential is pd or tanh");
      }
    } else if (a == "--chain") {
      o.chain = true;
    } else if (a == "--kp") {
      o.kp = triple(a, value());
    } else if (a == "--kd") {
      o.kd = triple(a, value());
    } else if (a == "--period") {
      o.period = number(a, value());
    } else if (a == "--noise") {
      const char* text = value();
      Eigen::Vector4d v;
      if (std::sscanf(text, "%lf,%lf,%lf,%lf", &v(0), &v(1), &v(2), &v(3)) != 4 || !v.allFinite()) {
        usage("--noise needs four standard deviations Q,QD,X,FE");
      }
      o.noise = v;
    } else if (a == "--encoder") {
      o.encoder = number(a, value());
    } else if (a == "--fe-bias") {
      o.fe_bias = number(a, value());
    } else if (a == "--delay") {
      o.delay = static_cast<int>(number(a, value()));
    } else if (a == "--seed") {
      o.seed = static_cast<std::uint64_t>(number(a, value()));
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      usage(("unknown option " + a).c_str());
    } else {
      names.push_back(a);
    }
  }

  if (o.sensor() && !o.period) {
    o.period = 1e-3;  // a sensor model acts at control ticks: a 1 kHz loop unless told otherwise
    std::printf("a sensor model needs a fixed-period loop: running at --period 1e-3\n");
  }
  const std::map<std::string, std::function<void()>> scenarios = {
      {"impedance_t1_lissajous",
       [&] { run_impedance(ictl::scenarios::impedance_t1_lissajous(), o); }},
      {"impedance_t2_ring", [&] { run_impedance(ictl::scenarios::impedance_t2_ring(), o); }},
      {"impedance_t2_ring_phased",
       [&] { run_impedance(ictl::scenarios::impedance_t2_ring_phased(), o); }},
      {"stiffness_t1_rotradi", [&] { run_stiffness(ictl::scenarios::stiffness_t1_rotradi(), o); }},
      {"stiffness_t1_scara", [&] { run_stiffness(ictl::scenarios::stiffness_t1_scara(), o); }},
      {"stiffness_t2_rotradi", [&] { run_stiffness(ictl::scenarios::stiffness_t2_rotradi(), o); }},
      {"stiffness_t2_scara", [&] { run_stiffness(ictl::scenarios::stiffness_t2_scara(), o); }},
      {"stiffness_t3a_rotradi",
       [&] { run_stiffness(ictl::scenarios::stiffness_t3a_rotradi(), o); }},
      {"stiffness_t3b_rotradi",
       [&] { run_stiffness(ictl::scenarios::stiffness_t3b_rotradi(), o); }},
  };
  if (names.empty() || (names.size() == 1 && names[0] == "all")) {
    names.clear();
    for (const auto& kv : scenarios) {
      names.push_back(kv.first);
    }
  }
  try {
    std::filesystem::create_directories(o.out);
    for (const auto& n : names) {
      const auto it = scenarios.find(n);
      if (it == scenarios.end()) {
        usage(("unknown scenario " + n).c_str());
      }
      it->second();
    }
  } catch (const std::exception& e) {
    std::cerr << "ictl_reproduce: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
