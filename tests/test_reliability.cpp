// Reliability: bad configuration is rejected with its message; faulty readings injected into
// running paper scenarios never yield a non-finite or out-of-limit command and never reach the
// estimates; a path through a singular configuration stays defined; estimates stay in their box;
// the simulator names what diverged; 10^6 random and extreme inputs to every saturation function
// and controller.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ictl/ictl.hpp"
#include "support/rejection.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Arm = ictl::TwoLinkArm<double>;
using Impedance = ictl::AdaptiveImpedanceController<Arm>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- 1. Validation at construction -----------------------------------------------------------

TEST(Validation, EveryConstructorNamesTheParameterItsValueAndTheCondition) {
  using F = ictl::JointFriction<double, 2>;
  EXPECT_REJECTED(F(Vec2(-1, 0), Vec2::Zero(), Vec2::Zero()), "viscous[1] = -1 must be >= 0");
  EXPECT_REJECTED(F(Vec2::Zero(), Vec2(kNaN, 0), Vec2::Zero()),
                  "coulomb_pos[1] = nan must be >= 0");
  EXPECT_REJECTED(F(Vec2::Zero(), Vec2::Zero(), Vec2(0, kInf)),
                  "coulomb_neg[2] = inf must be finite");
  EXPECT_REJECTED(F(Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 0.0),
                  "stick_velocity = 0 must be > 0");
  EXPECT_REJECTED(F(Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 1e-3, -1.0),
                  "relaxation_time = -1 must be > 0");

  EXPECT_REJECTED(ictl::RingSurface<double>(Vec2(kNaN, 0), 0.24, 5000),
                  "x_o[1] = nan must be finite");
  EXPECT_REJECTED(ictl::RingSurface<double>(Vec2(0, 0), -0.24, 5000), "rho_e = -0.24 must be > 0");
  EXPECT_REJECTED(ictl::PlaneSurface<double>(Vec3::Zero(), Vec3::Zero(), 1e4),
                  "normal must be non-zero");
  EXPECT_REJECTED(ictl::PlaneSurface<double>(Vec3::Zero(), Vec3::UnitZ(), 0.0),
                  "k_e = 0 must be > 0");
  EXPECT_REJECTED(ictl::LissajousPath<double>(Vec2::Zero(), 0.0, 1, 1), "rho = 0 must be > 0");
  EXPECT_REJECTED(ictl::CirclePath<double>(Vec2::Zero(), 0.25, kNaN), "omega = nan must be finite");
  EXPECT_REJECTED((ictl::SetPoint<double, 3>(Vec3(0, kInf, 0))), "x_d[2] = inf must be finite");
  EXPECT_REJECTED((ictl::PiecewiseLinearPath<double, 3>(Vec3::Zero(), {Vec3::Zero()}, {1.0, 2.0})),
                  "needs one duration per waypoint");
  EXPECT_REJECTED((ictl::PiecewiseLinearPath<double, 3>(Vec3::Zero(), {Vec3::Zero()}, {-1.0})),
                  "duration = -1 must be > 0");
  EXPECT_REJECTED((ictl::PiecewiseLinearPath<double, 3, 2>(
                      Vec3::Zero(), {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, {1.0, 1.0, 1.0})),
                  "3 waypoints exceed the capacity MaxWaypoints = 2");

  ictl::Rotradi<>::Parameters p;
  p.l2 = 0;
  EXPECT_REJECTED(ictl::Rotradi<>{p}, "l2 = 0 must be > 0");
  ictl::Scara<>::Parameters t = ictl::Scara<>::paper_parameters();
  t(3) = -1.16;
  EXPECT_REJECTED(ictl::Scara<>{t}, "theta_4 = -1.16 must be > 0");
  EXPECT_REJECTED(Arm(Arm::KinParams(0.45, kNaN), Arm::table1_dynamics(), Arm::Friction()),
                  "theta_k[2] = nan must be finite");

  // The simulators' settings.
  ictl::SimulationSettings set;
  set.step = 0;
  EXPECT_REJECTED(ictl::detail::make_grid(set), "step = 0 must be > 0");
  set.step = 1e-4;
  set.duration = kInf;
  EXPECT_REJECTED(ictl::detail::make_grid(set), "duration = inf must be finite");
  set.duration = 1;
  set.divergence_bound = 0;
  EXPECT_REJECTED(ictl::detail::make_grid(set), "divergence_bound = 0 must be > 0");

  // Potentials, and the stiffness law's fault bounds.
  EXPECT_REJECTED((ictl::PdPotential<double, 2>(Vec2(1, -1))), "K_P must be a positive definite");
  EXPECT_REJECTED((ictl::TanhPotential<double, 2>(Vec2(kNaN, 1))), "must be finite");
  {
    using Sat = ictl::LinearTanhSaturation<double>;
    using SatD = ictl::HardSaturation<double>;
    ictl::SaturatingStiffnessController<ictl::Scara<>>::Gains g;
    g.K_P = Vec3(750, 750, 700);
    g.K_D = Vec3(150, 150, 1900);
    g.T = Vec3(150, 15, 130);
    g.rule = ictl::DesignRule::remark2;
    g.bounds.qd = 0;
    EXPECT_REJECTED((ictl::SaturatingStiffnessController<ictl::Scara<>>(
                        ictl::Scara<>(), g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                        {SatD(3), SatD(3), SatD(32)})),
                    "bounds.qd = 0 must be > 0");
  }

  // The closed loop's actuator limits.
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                      Impedance::Options::unclipped());
  using Loop =
      ictl::ClosedLoop<Arm, Impedance, ictl::FreeSpace<double, 2>, ictl::LissajousPath<double>>;
  Loop::Options lo;
  lo.torque_limit = Vec2(150, 0);
  EXPECT_REJECTED(Loop(Arm(), law, {}, ictl::LissajousPath<double>(s.x_o, s.rho, 3, 2), lo),
                  "torque_limit[2] = 0 must be > 0 (infinity for none)");
  // The sampled loop's settings.
  const Loop loop(Arm(), law, {}, ictl::LissajousPath<double>(s.x_o, s.rho, 3, 2));
  const auto X0 = loop.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero());
  auto sampled = [&](auto edit) {
    ictl::SampledSettings ss;
    ss.duration = 0.01;
    edit(ss);
    ictl::simulate_sampled(loop, X0, ss, [](const auto&) {});
  };
  EXPECT_REJECTED(sampled([](auto& ss) { ss.period = -1e-3; }), "period = -0.001 must be > 0");
  EXPECT_REJECTED(sampled([](auto& ss) { ss.substeps = 0; }), "substeps = 0 must be >= 1");
  EXPECT_EQ(ictl_support::rejection([&] { sampled([](auto&) {}); }), "accepted");
  lo = Loop::Options();
  lo.measured_acceleration = true;
  EXPECT_REJECTED(Loop(Arm(), law, {}, ictl::LissajousPath<double>(s.x_o, s.rho, 3, 2), lo),
                  "measured_acceleration needs a plant without Coulomb friction");
}

// Every gain without a safe default starts unset; a field the user forgets is rejected by name.
TEST(Validation, EveryGainLeftUnsetIsRejectedByName) {
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  const Impedance::Gains fresh;
  using Field = std::pair<const char*, std::function<void(Impedance::Gains&)>>;
  const std::vector<Field> impedance = {
      {"M_d", [&](auto& g) { g.M_d = fresh.M_d; }},
      {"B_d", [&](auto& g) { g.B_d = fresh.B_d; }},
      {"K_d", [&](auto& g) { g.K_d = fresh.K_d; }},
      {"K_D", [&](auto& g) { g.K_D = fresh.K_D; }},
      {"Gamma_d", [&](auto& g) { g.Gamma_d = fresh.Gamma_d; }},
      {"Gamma_k", [&](auto& g) { g.Gamma_k = fresh.Gamma_k; }},
      {"Lambda_k", [&](auto& g) { g.Lambda_k = fresh.Lambda_k; }},
      {"lambda", [&](auto& g) { g.lambda = fresh.lambda; }},
      {"lambda_a", [&](auto& g) { g.lambda_a = fresh.lambda_a; }},
  };
  for (const auto& [name, forget] : impedance) {
    Impedance::Gains g = s.gains;
    forget(g);
    EXPECT_REJECTED(
        Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), g, s.theta_d0, s.theta_k0),
        std::string(name) + " was not set");
  }
  EXPECT_REJECTED(
      Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), fresh, s.theta_d0, s.theta_k0),
      "M_d was not set");

  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Stiffness = ictl::SaturatingStiffnessController<ictl::Scara<>>;
  const Stiffness::Gains unset;
  Stiffness::Gains paper;
  paper.K_P = Vec3(750, 750, 700);
  paper.K_D = Vec3(150, 150, 1900);
  paper.T = Vec3(150, 15, 130);
  paper.rule = ictl::DesignRule::remark2;
  auto build = [&](const Stiffness::Gains& g) {
    return Stiffness(ictl::Scara<>(), g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                     {SatD(3), SatD(3), SatD(32)});
  };
  EXPECT_EQ(ictl_support::rejection([&] { build(paper); }), "accepted");
  using StiffnessField = std::pair<const char*, std::function<void(Stiffness::Gains&)>>;
  const std::vector<StiffnessField> stiffness = {
      {"K_P", [&](auto& g) { g.K_P = unset.K_P; }},
      {"K_D", [&](auto& g) { g.K_D = unset.K_D; }},
      {"T", [&](auto& g) { g.T = unset.T; }},
  };
  for (const auto& [name, forget] : stiffness) {
    Stiffness::Gains g = paper;
    forget(g);
    EXPECT_REJECTED(build(g), std::string(name) + " was not set");
  }
  // The fields with a default keep a safe one: SP-SD, and the guaranteed reading of (19), which
  // rejects the paper's gains (they need the Remark 2 opt-in).
  Stiffness::Gains defaults = paper;
  defaults.rule = unset.rule;
  EXPECT_EQ(unset.form, ictl::StiffnessForm::sp_sd);
  EXPECT_REJECTED(build(defaults), "do not guarantee |u_i| < T_i");
}

TEST(Validation, ControllerSafetyOptions) {
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  auto make = [&](auto edit) {
    Impedance::Options o = Impedance::Options::unclipped();
    edit(o);
    Impedance(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
              ictl::AccelerationSource::filtered, o);
  };
  EXPECT_REJECTED(make([](auto& o) { o.torque_limit(0) = -1; }),
                  "torque_limit[1] = -1 must be > 0");
  EXPECT_REJECTED(make([](auto& o) { o.bounds.fe = 0; }), "bounds.fe = 0 must be > 0");
  EXPECT_REJECTED(make([](auto& o) { o.singularity = 0.7; }),
                  "singularity = 0.7 must lie in (0, 0.5)");
  EXPECT_REJECTED(make([](auto& o) { o.theta_d_min(0) = 3; }),
                  "theta_d^(0)[1] = 2 lies outside its box [3, inf]");
  EXPECT_REJECTED(make([](auto& o) { o.theta_k_max(1) = 0.1; }),
                  "theta_k^(0)[2] = 0.6 lies outside its box [-inf, 0.1]");
  EXPECT_REJECTED(make([](auto& o) {
                    o.theta_k_min(0) = 0.7;
                    o.theta_k_max(0) = 0.6;
                  }),
                  "theta_k_min[1] = 0.7 must be <= theta_k_max[1] = 0.6");
  EXPECT_EQ(ictl_support::rejection([&] { make([](auto&) {}); }), "accepted");
}

// --- 2. Faulty readings injected into running paper scenarios ----------------------------------

enum class Fault { nan_q, inf_qd, huge_fe, nan_x, denormal_q };

template <class Law>
typename Law::MeasurementType corrupt(typename Law::MeasurementType m, Fault f) {
  switch (f) {
    case Fault::nan_q:
      m.q(0) = kNaN;
      break;
    case Fault::inf_qd:
      m.qd(1) = -kInf;
      break;
    case Fault::huge_fe:
      m.fe(0) = 1e300;
      break;
    case Fault::nan_x:
      m.x(1) = kNaN;
      break;
    case Fault::denormal_q:
      m.q(1) = std::numeric_limits<double>::denorm_min();
      break;  // valid, odd
  }
  return m;
}

struct Trace {
  std::vector<double> t;
  std::vector<double> error;  // |x_d - x|
  int faulty_ticks = 0;
  bool commands_ok = true;       // finite, within the limits
  bool estimates_frozen = true;  // state unchanged across every faulty tick
  bool status_flagged = true;    // every faulty tick reported invalid_measurement
};

// A 10 kHz loop on the built-in plant (ictl::step, command held over the period), with bursts of
// faulty readings (of the kinds given) at random ticks when `inject` is set.
template <class Loop>
Trace run_with_faults(const Loop& loop, const typename Loop::State& X0, double duration,
                      bool inject, unsigned seed, const std::vector<Fault>& kinds) {
  constexpr int N = Loop::N;
  using JointVector = typename Loop::JointVector;
  using PlantState = Eigen::Matrix<double, 2 * N, 1>;
  const double dt = 1e-4;
  std::mt19937 gen(seed);
  // Bursts start between 0.1 s and 2 s before the end, so the last second is after all of them.
  std::uniform_int_distribution<int> burst_start(1000, static_cast<int>((duration - 2.0) / dt));
  std::uniform_int_distribution<std::size_t> kind(0, kinds.size() - 1);
  std::vector<int> starts;
  starts.reserve(6);
  for (int b = 0; b < 6; ++b) {
    starts.push_back(burst_start(gen));
  }
  Trace tr;
  typename Loop::State X = X0;
  auto c = typename Loop::ControllerState(X0.template tail<Loop::NC>());
  const JointVector limits = loop.options().torque_limit;
  const int steps = static_cast<int>(duration / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const JointVector q = X.template head<N>(), qd = X.template segment<N>(N);
    auto m = loop.measure(q, qd);
    bool faulty = false;
    if (inject) {
      for (int s0 : starts) {
        if (k >= s0 && k < s0 + 20) {  // 2 ms bursts
          m = corrupt<std::decay_t<decltype(loop.controller())>>(m, kinds[kind(gen)]);
          faulty = true;
        }
      }
    }
    const auto before = c;
    const auto out = ictl::step(loop.controller(), m, loop.trajectory().at(t), c, dt);
    if (faulty) {
      ++tr.faulty_ticks;
      tr.estimates_frozen = tr.estimates_frozen && (c - before).norm() == 0.0;
      tr.status_flagged =
          tr.status_flagged && out.status == ictl::ControlStatus::invalid_measurement;
    }
    tr.commands_ok =
        tr.commands_ok && out.u.allFinite() && (out.u.cwiseAbs().array() <= limits.array()).all();
    if (k % 10 == 0) {
      tr.t.push_back(t);
      tr.error.push_back((loop.trajectory().at(t).x - loop.measure(q, qd).x).norm());
    }
    const JointVector tau = loop.saturate(out.u);
    PlantState y;
    y << q, qd;
    auto f = [&](double, const PlantState& z) {
      PlantState dz;
      dz << z.template tail<N>(),
          loop.plant_acceleration(z.template head<N>(), z.template tail<N>(), tau);
      return dz;
    };
    y = ictl::rk4_step(f, t, y, dt);
    X.template head<2 * N>() = y;
    X.template tail<Loop::NC>() = c;
  }
  return tr;
}

// Largest difference of the tracking errors of two runs from time t0 on.
double worst_difference(const Trace& a, const Trace& b, double t0) {
  double worst = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    if (a.t[k] >= t0) {
      worst = std::max(worst, std::abs(a.error[k] - b.error[k]));
    }
  }
  return worst;
}

TEST(Faults, ImpedanceScenarioRidesThroughFaultyReadings) {
  // [AI] Test 2 (phased ring), the law with the motors' limits (150, 15) N m in its options.
  auto s = ictl::scenarios::impedance_t2_ring_phased();
  const Arm plant;
  Impedance::Options o;
  o.torque_limit = Vec2(150, 15);
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                      ictl::AccelerationSource::filtered, o);
  using Loop =
      ictl::ClosedLoop<Arm, Impedance, ictl::RingSurface<double>, ictl::CirclePath<double>>;
  Loop::Options lo;
  lo.torque_limit = o.torque_limit;
  const Loop loop(plant, law, ictl::RingSurface<double>(s.x_o, s.rho_e, s.k_e),
                  ictl::CirclePath<double>(s.x_o, s.rho, s.omega_a, s.phase), lo);
  const auto X0 = loop.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero());
  const std::vector<Fault> kinds = {Fault::nan_q, Fault::inf_qd, Fault::huge_fe, Fault::nan_x};
  const Trace clean = run_with_faults(loop, X0, 6.0, false, 1, kinds);
  const Trace faulty = run_with_faults(loop, X0, 6.0, true, 1, kinds);
  EXPECT_EQ(faulty.faulty_ticks, 120);
  EXPECT_TRUE(faulty.commands_ok);
  EXPECT_TRUE(faulty.estimates_frozen);
  EXPECT_TRUE(faulty.status_flagged);
  // After the last burst (it ends by 2 s before the end) the run is back where the clean one is:
  // over the last second the tracking errors agree to 1 mm (measured: 0.05 mm).
  const double worst = worst_difference(clean, faulty, 5.0);
  std::printf("faults: %d faulty ticks; last second |error - clean error| <= %.3g m\n",
              faulty.faulty_ticks, worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(Faults, StiffnessScenariosRideThroughFaultyReadings) {
  // [SS] Test 2 (three-segment path) on both robots; the law reads q, qdot and x (not f_e).
  for (auto s : {ictl::scenarios::stiffness_t2_rotradi(), ictl::scenarios::stiffness_t2_scara()}) {
    ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
      const std::vector<Fault> kinds = {Fault::nan_q, Fault::inf_qd, Fault::nan_x};
      const Trace clean = run_with_faults(loop, X0, 6.0, false, 2, kinds);
      const Trace faulty = run_with_faults(loop, X0, 6.0, true, 2, kinds);
      EXPECT_EQ(faulty.faulty_ticks, 120) << s.name;
      EXPECT_TRUE(faulty.commands_ok) << s.name;
      EXPECT_TRUE(faulty.status_flagged) << s.name;
      // A 2 ms burst of held gravity compensation moves the arm little; the law then pulls it back
      // onto the path: over the last second the errors agree to 1 mm.
      const double worst = worst_difference(clean, faulty, 5.0);
      std::printf("%s: %d faulty ticks; last second |error - clean error| <= %.3g m\n",
                  s.name.c_str(), faulty.faulty_ticks, worst);
      EXPECT_LT(worst, 1e-3) << s.name;
    });
  }
}

// --- 3. Singular configuration, projection, divergence
// --------------------------------------------

TEST(Singularity, ArmDrivenThroughFullStretchStaysDefined) {
  // A reference that leaves the workspace (|x_d| up to 1.15 m > l1 + l2 = 0.9 m) drives the arm to
  // full stretch, where J and J^ are singular (sin q2 = 0): the law switches to the damped inverse
  // (status singular_jacobian), every command stays finite and within the limits.
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  Impedance::Options o;
  o.torque_limit = Vec2(150, 15);
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0,
                      Arm::table1_kinematics(), ictl::AccelerationSource::filtered, o);
  using Loop =
      ictl::ClosedLoop<Arm, Impedance, ictl::FreeSpace<double, 2>, ictl::LissajousPath<double>>;
  Loop::Options lo;
  lo.torque_limit = o.torque_limit;
  const Loop loop(Arm(), law, {}, ictl::LissajousPath<double>(Vec2(0.45, -0.45), 0.45, 1.0, 1.0),
                  lo);
  ictl::SimulationSettings set;
  set.duration = 6.0;
  double min_sin = 1;
  int singular = 0, samples = 0;
  bool finite = true;
  ictl::simulate(loop, loop.initial_state(Vec2(0.0, M_PI / 2), Vec2::Zero()), set,
                 [&](double t, const Loop::State& X) {
                   const auto sig = loop.signals(t, X);
                   ++samples;
                   singular += sig.output.status == ictl::ControlStatus::singular_jacobian;
                   finite = finite && sig.output.u.allFinite() &&
                            (sig.output.u.cwiseAbs().array() <= o.torque_limit.array()).all();
                   min_sin = std::min(min_sin, std::abs(std::sin(X(1))));
                 });
  std::printf("min |sin q2| = %.3g, %d of %d samples on the damped inverse\n", min_sin, singular,
              samples);
  EXPECT_TRUE(finite);
  EXPECT_LT(min_sin, 0.05);  // it really went through (near) full stretch
  EXPECT_GT(singular, 0);
}

TEST(Projection, EstimatesStayInTheirBox) {
  // [AI] Test 1 takes theta_d1^ to 60 in its first 0.2 s (Gamma_d1 = 2000); a box [1, 4] holds it.
  auto s = ictl::scenarios::impedance_t1_lissajous();
  s.duration = 3.0;
  Impedance::Options o = Impedance::Options::unclipped();
  o.theta_d_min(0) = 1.0;
  o.theta_d_max(0) = 4.0;
  o.theta_k_min = Vec2(0.4, 0.4);
  o.theta_k_max = Vec2(0.55, 0.65);
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                      ictl::AccelerationSource::filtered, o);
  using Loop =
      ictl::ClosedLoop<Arm, Impedance, ictl::FreeSpace<double, 2>, ictl::LissajousPath<double>>;
  const Loop loop(Arm(), law, {}, ictl::LissajousPath<double>(s.x_o, s.rho, s.omega_a, s.omega_b));
  ictl::SimulationSettings set;
  set.duration = s.duration;
  set.step = s.step;
  double lo = INFINITY, hi = -INFINITY, xi_end = 0;
  ictl::simulate(loop, loop.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero()), set,
                 [&](double t, const Loop::State& X) {
                   const auto sig = loop.signals(t, X);
                   lo = std::min(lo, sig.controller_state.theta_d_hat()(0));
                   hi = std::max(hi, sig.controller_state.theta_d_hat()(0));
                   xi_end = sig.output.xi.norm();
                 });
  std::printf("theta_d1^ in [%.6f, %.6f] with the box [1, 4]; final |xi~| = %.3g m\n", lo, hi,
              xi_end);
  // The rate is zeroed at the faces and the state projected after every step (without the latter,
  // RK4's stages carry theta_d1^ to 4.036 and 0.998 with Gamma_d1 = 2000).
  EXPECT_GE(lo, 1.0);
  EXPECT_LE(hi, 4.0);
  EXPECT_GT(hi, 3.99);  // the box was active
  EXPECT_LT(xi_end, 5e-3);
}

TEST(Divergence, TheSimulatorNamesTheTimeAndTheVariable) {
  // (41) as printed at h = 1e-4 s, with the law's fault bounds opened so it does not fall back to
  // holding: the closed loop blows up within 0.2 s and the simulator says when and what.
  const auto s = ictl::scenarios::impedance_t2_ring();
  Impedance::Options o = Impedance::Options::unclipped();
  o.bounds.q = o.bounds.qd = o.bounds.x = o.bounds.fe = o.bounds.qdd = 1e300;
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                      ictl::AccelerationSource::filtered, o);
  using Loop =
      ictl::ClosedLoop<Arm, Impedance, ictl::RingSurface<double>, ictl::CirclePath<double>>;
  const Loop loop(Arm(), law, ictl::RingSurface<double>(s.x_o, s.rho_e, s.k_e),
                  ictl::CirclePath<double>(s.x_o, s.rho, s.omega_a, s.phase));
  EXPECT_EQ(loop.state_name(1), "q2");
  EXPECT_EQ(loop.state_name(4), "theta_d^1");
  EXPECT_EQ(loop.state_name(4 + 5 + 2 + 2 + 2 + 2 + 1), "W_k(2,1)");
  ictl::SimulationSettings set;
  set.step = 1e-4;
  set.duration = 2.0;
  try {
    ictl::simulate(loop, loop.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero()), set,
                   [](double, const Loop::State&) {});
    FAIL() << "no divergence";
  } catch (const ictl::SimulationDiverged& e) {
    std::printf("%s\n", e.what());
    EXPECT_FALSE(e.variable().empty());
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 0.5);
    EXPECT_NE(std::string(e.what()).find(e.variable()), std::string::npos);
  }
}

// --- 4. Random and extreme inputs ------------------------------------------------------------

double extreme(std::mt19937& gen) {
  static const double special[] = {0.0,
                                   -0.0,
                                   1e300,
                                   -1e300,
                                   kInf,
                                   -kInf,
                                   kNaN,
                                   std::numeric_limits<double>::denorm_min(),
                                   -std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::max(),
                                   1e-300};
  std::uniform_int_distribution<int> pick(0, 15);
  std::uniform_real_distribution<double> e(-12, 12), u(-1, 1);
  const int k = pick(gen);
  if (k < 12) {
    return special[k];
  }
  return u(gen) * std::pow(10.0, e(gen));
}

constexpr int kRandomInputs = 1000000;

TEST(RandomInputs, SaturationFunctionsStayFiniteAndBounded) {
  std::mt19937 gen(21);
  const ictl::HardSaturation<> hard(3.0);
  const ictl::TanhSaturation<> th(3.0);
  const ictl::LinearTanhSaturation<> lt(2.7, 3.0);
  for (int k = 0; k < kRandomInputs; ++k) {
    const double s = extreme(gen);
    for (double v : {hard(s), th(s), lt(s)}) {
      ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 3.0) << "s = " << s;
    }
    for (double d : {hard.derivative(s), th.derivative(s), lt.derivative(s)}) {
      ASSERT_TRUE(d >= 0.0 && d <= 1.0) << "D+sigma at s = " << s;
    }
    for (double i : {hard.integral(s), th.integral(s), lt.integral(s)}) {
      ASSERT_FALSE(std::isnan(i)) << "integral at s = " << s;  // may be +inf for |s| near DBL_MAX
      ASSERT_GE(i, 0.0);
    }
  }
}

template <class Law>
void random_steps(const Law& law, typename Law::State state, const Eigen::VectorXd& limits,
                  unsigned seed, int count) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> coin(0, 3);
  int faults = 0;
  for (int k = 0; k < count; ++k) {
    typename Law::MeasurementType m;
    typename Law::Reference r;
    // Mostly plausible readings, a quarter with one field replaced by an extreme value.
    for (int i = 0; i < m.q.size(); ++i) {
      m.q(i) = 3 * u(gen);
      m.qd(i) = 2 * u(gen);
    }
    for (int j = 0; j < m.x.size(); ++j) {
      m.x(j) = 0.5 * u(gen);
      m.fe(j) = 10 * u(gen);
      r.x(j) = m.x(j) + 0.05 * u(gen);
      r.xd(j) = 0.5 * u(gen);
    }
    if (coin(gen) == 0) {
      double* fields[] = {&m.q(0), &m.qd(1), &m.x(0), &m.fe(1), &r.x(1), &r.xd(0)};
      *fields[std::uniform_int_distribution<int>(0, 5)(gen)] = extreme(gen);
    }
    const auto before = state;
    const auto out = ictl::step(law, m, r, state, 1e-3);
    ASSERT_TRUE(out.u.allFinite()) << "step " << k;
    for (int i = 0; i < out.u.size(); ++i) {
      ASSERT_LE(std::abs(out.u(i)), limits(i)) << "step " << k;
    }
    ASSERT_TRUE(state.allFinite()) << "step " << k;
    if (out.status == ictl::ControlStatus::invalid_measurement ||
        out.status == ictl::ControlStatus::non_finite) {
      ++faults;
      ASSERT_EQ((state - before).norm(), 0.0);  // nothing of a fault reaches the state
    }
    if (!state.allFinite() || (state.size() > 0 && state.cwiseAbs().maxCoeff() > 1e6)) {
      state = before;  // keep the state plausible
    }
  }
  std::printf("%d steps, %d on the fault path\n", count, faults);
}

TEST(RandomInputs, EveryControllerStepIsFiniteAndWithinItsLimits) {
  const auto s = ictl::scenarios::impedance_t2_ring();
  Impedance::Options o;
  o.torque_limit = Vec2(150, 15);
  const Impedance pd(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                     ictl::AccelerationSource::filtered, o);
  const ictl::AdaptiveImpedanceController<Arm, ictl::TanhPotential<double, 2>> tanh_law(
      Arm(), ictl::TanhPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
      ictl::AccelerationSource::filtered,
      ictl::AdaptiveImpedanceController<Arm, ictl::TanhPotential<double, 2>>::Options(o));
  ictl::Measurement<double, 2, 2> m0;
  m0.q = Vec2(0.2, 0.9);
  random_steps(pd, pd.initial_state(m0), o.torque_limit, 1, kRandomInputs / 4);
  random_steps(tanh_law, tanh_law.initial_state(m0), o.torque_limit, 2, kRandomInputs / 4);

  // Both stiffness forms on both robots, with the gains, saturations and limits of [SS] Test 2.
  unsigned seed = 3;
  for (auto form : {ictl::StiffnessForm::sp_sd, ictl::StiffnessForm::spd}) {
    for (auto s3 :
         {ictl::scenarios::stiffness_t2_rotradi(), ictl::scenarios::stiffness_t2_scara()}) {
      s3.form = form;
      ictl::scenarios::with_loop(s3, [&](const auto& loop, const auto& /*X0*/) {
        random_steps(loop.controller(), {}, loop.options().torque_limit, seed++, kRandomInputs / 8);
      });
    }
  }
}

}  // namespace
