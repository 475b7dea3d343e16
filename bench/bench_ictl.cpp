// Google Benchmark suite of the library and its peers, all on the same states. Every peer is
// checked to agree with the library before anything is timed (the program aborts otherwise). Each
// benchmark reports allocs/iter, every heap allocation of the process during its timed loop.
//
//   build/bench/ictl_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>

#include "ictl/ictl.hpp"
#include "ictl/scenarios/runner.hpp"
#include "peers/dynamic_eigen.hpp"
#include "support/allocation_counter.hpp"
#ifdef ICTL_BENCH_HAVE_KDL
#include "peers/kdl_models.hpp"
#endif
#ifdef ICTL_BENCH_HAVE_MUJOCO
#include "peers/mujoco_arm.hpp"
#endif

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Arm = ictl::TwoLinkArm<double>;
using Impedance = ictl::AdaptiveImpedanceController<Arm>;
using Sat = ictl::LinearTanhSaturation<double>;
using SatD = ictl::HardSaturation<double>;

constexpr int kStates = 64;  // cycled through, so no call sees constant inputs

template <int N>
std::array<Eigen::Matrix<double, N, 1>, kStates> random_vectors(unsigned seed, double scale) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::array<Eigen::Matrix<double, N, 1>, kStates> out;
  for (auto& v : out) {
    for (int i = 0; i < N; ++i) {
      v(i) = u(gen);
    }
  }
  return out;
}

// Runs f(k) in the timed loop and reports heap allocations per iteration.
template <class F>
void timed(benchmark::State& state, F&& f) {
  const std::int64_t before = ictl_support::allocations();
  int k = 0;
  for (auto _ : state) {
    f(k);
    k = (k + 1) % kStates;
  }
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(ictl_support::allocations() - before),
                         benchmark::Counter::kAvgIterations);
}

[[noreturn]] void disagree(const char* what, double error) {
  std::fprintf(stderr, "ictl_bench: %s disagrees with the library (error %.3g); nothing timed\n",
               what, error);
  std::exit(1);
}

// --- Shared inputs ---------------------------------------------------------------------------

const auto q2s = random_vectors<2>(1, 3.0);
const auto qd2s = random_vectors<2>(2, 2.0);
const auto qdd2s = random_vectors<2>(3, 10.0);
const auto fe2s = random_vectors<2>(4, 5.0);
const auto q3s = random_vectors<3>(5, 3.0);
const auto qd3s = random_vectors<3>(6, 2.0);

const Arm& arm() {
  static const Arm a;
  return a;
}
const ictl::Rotradi<>& rotradi() {
  static const ictl::Rotradi<> r;
  return r;
}
const ictl::Scara<>& scara() {
  static const ictl::Scara<> s;
  return s;
}

// --- Models --------------------------------------------------------------------------------------

void BM_Arm_M(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(arm().inertia(Arm::workspace(q2s[k]))); });
}
void BM_Arm_Cqd(benchmark::State& s) {
  timed(s,
        [](int k) { benchmark::DoNotOptimize(arm().coriolis(Arm::workspace(q2s[k]), qd2s[k])); });
}
void BM_Arm_g(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(arm().gravity(Arm::workspace(q2s[k]))); });
}
void BM_Arm_J(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(arm().jacobian(Arm::workspace(q2s[k]))); });
}
void BM_Arm_MCg(benchmark::State& s) {  // the three together, with one ws evaluation
  timed(s, [](int k) {
    const auto t = Arm::workspace(q2s[k]);
    benchmark::DoNotOptimize(arm().inertia(t));
    benchmark::DoNotOptimize(arm().coriolis(t, qd2s[k]));
    benchmark::DoNotOptimize(arm().gravity(t));
  });
}
void BM_Arm_Yk(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(Arm::kinematic_regressor(Arm::workspace(q2s[k]), qd2s[k]));
  });
}
void BM_Arm_Yd(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(Arm::dynamic_regressor(Arm::workspace(q2s[k]), qd2s[k], qdd2s[k]));
  });
}
void BM_Arm_Ye(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(Arm::contact_regressor(Arm::workspace(q2s[k]), fe2s[k]));
  });
}
void BM_Arm_MCg_Dynamic(benchmark::State& s) {
  const Eigen::VectorXd d = Arm::table1_dynamics();
  timed(s, [&](int k) {
    const Eigen::VectorXd q = q2s[k], qd = qd2s[k];
    benchmark::DoNotOptimize(ictl_bench::dynamic::arm_inertia(q, d));
    benchmark::DoNotOptimize(ictl_bench::dynamic::arm_coriolis(q, qd, d));
    benchmark::DoNotOptimize(ictl_bench::dynamic::arm_gravity(q, d));
  });
}
BENCHMARK(BM_Arm_M);
BENCHMARK(BM_Arm_Cqd);
BENCHMARK(BM_Arm_g);
BENCHMARK(BM_Arm_J);
BENCHMARK(BM_Arm_MCg);
BENCHMARK(BM_Arm_Yk);
BENCHMARK(BM_Arm_Yd);
BENCHMARK(BM_Arm_Ye);
BENCHMARK(BM_Arm_MCg_Dynamic);

template <class Robot>
const Robot& robot3();
template <>
const ictl::Rotradi<>& robot3<ictl::Rotradi<>>() {
  return rotradi();
}
template <>
const ictl::Scara<>& robot3<ictl::Scara<>>() {
  return scara();
}

template <class Robot>
void BM_Robot3_M(benchmark::State& s) {
  timed(s,
        [](int k) { benchmark::DoNotOptimize(robot3<Robot>().inertia(Robot::workspace(q3s[k]))); });
}
template <class Robot>
void BM_Robot3_Cqd(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(robot3<Robot>().coriolis(Robot::workspace(q3s[k]), qd3s[k]));
  });
}
template <class Robot>
void BM_Robot3_g(benchmark::State& s) {
  timed(s,
        [](int k) { benchmark::DoNotOptimize(robot3<Robot>().gravity(Robot::workspace(q3s[k]))); });
}
template <class Robot>
void BM_Robot3_J(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(robot3<Robot>().jacobian(Robot::workspace(q3s[k])));
  });
}
template <class Robot>
void BM_Robot3_MCg(benchmark::State& s) {
  timed(s, [](int k) {
    const auto t = Robot::workspace(q3s[k]);
    benchmark::DoNotOptimize(robot3<Robot>().inertia(t));
    benchmark::DoNotOptimize(robot3<Robot>().coriolis(t, qd3s[k]));
    benchmark::DoNotOptimize(robot3<Robot>().gravity(t));
  });
}
BENCHMARK_TEMPLATE(BM_Robot3_M, ictl::Rotradi<>)->Name("BM_Rotradi_M");
BENCHMARK_TEMPLATE(BM_Robot3_Cqd, ictl::Rotradi<>)->Name("BM_Rotradi_Cqd");
BENCHMARK_TEMPLATE(BM_Robot3_g, ictl::Rotradi<>)->Name("BM_Rotradi_g");
BENCHMARK_TEMPLATE(BM_Robot3_J, ictl::Rotradi<>)->Name("BM_Rotradi_J");
BENCHMARK_TEMPLATE(BM_Robot3_MCg, ictl::Rotradi<>)->Name("BM_Rotradi_MCg");
BENCHMARK_TEMPLATE(BM_Robot3_M, ictl::Scara<>)->Name("BM_Scara_M");
BENCHMARK_TEMPLATE(BM_Robot3_Cqd, ictl::Scara<>)->Name("BM_Scara_Cqd");
BENCHMARK_TEMPLATE(BM_Robot3_g, ictl::Scara<>)->Name("BM_Scara_g");
BENCHMARK_TEMPLATE(BM_Robot3_J, ictl::Scara<>)->Name("BM_Scara_J");
BENCHMARK_TEMPLATE(BM_Robot3_MCg, ictl::Scara<>)->Name("BM_Scara_MCg");

#ifdef ICTL_BENCH_HAVE_KDL
ictl_bench::kdl::Dynamics& kdl_arm() {
  static ictl_bench::kdl::Dynamics d(ictl_bench::kdl::arm_chain(), ictl_bench::kdl::arm_gravity());
  return d;
}
ictl_bench::kdl::Dynamics& kdl_rotradi() {
  static ictl_bench::kdl::Dynamics d(ictl_bench::kdl::rotradi_chain(),
                                     ictl_bench::kdl::rotradi_gravity());
  return d;
}
void BM_Arm_MCg_KDL(benchmark::State& s) {
  Eigen::Matrix2d M;
  Vec2 c, g;
  timed(s, [&](int k) {
    kdl_arm().inertia(q2s[k], M);
    kdl_arm().coriolis(q2s[k], qd2s[k], c);
    kdl_arm().gravity(q2s[k], g);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(g);
  });
}
void BM_Rotradi_MCg_KDL(benchmark::State& s) {
  Eigen::Matrix3d M;
  Vec3 c, g;
  timed(s, [&](int k) {
    kdl_rotradi().inertia(q3s[k], M);
    kdl_rotradi().coriolis(q3s[k], qd3s[k], c);
    kdl_rotradi().gravity(q3s[k], g);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(g);
  });
}
BENCHMARK(BM_Arm_MCg_KDL);
BENCHMARK(BM_Rotradi_MCg_KDL);
#endif

// --- Controllers ---------------------------------------------------------------------------------

const ictl::scenarios::ImpedanceScenario& ring() {
  static const auto s = ictl::scenarios::impedance_t2_ring();
  return s;
}
const Impedance& impedance() {
  static const Impedance law(Arm(), ictl::PdPotential<double, 2>(ring().K_P), ring().gains,
                             ring().theta_d0, ring().theta_k0, Impedance::Options::unclipped());
  return law;
}

struct ImpedanceInputs {
  std::array<Impedance::MeasurementType, kStates> m;
  std::array<Impedance::Reference, kStates> r;
  std::array<Impedance::State, kStates> s;
};
const ImpedanceInputs& impedance_inputs() {
  static const ImpedanceInputs in = [] {
    ImpedanceInputs v;
    const ictl::CirclePath<double> path(ring().x_o, ring().rho, ring().omega_a);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < kStates; ++k) {
      v.m[k].q = Vec2(0.2 + 0.3 * u(gen), 0.9 + 0.3 * u(gen));
      v.m[k].qd = qd2s[k];
      v.m[k].x = Arm::position(Arm::workspace(v.m[k].q), Arm::table1_kinematics());
      v.m[k].fe = fe2s[k];
      v.r[k] = path.at(0.1 * k);
      v.s[k] = impedance().initial_state(v.m[k]);
      v.s[k].theta_d_hat() += 0.1 * Arm::DynParams::Random();
      v.s[k].x_fe() = 1e-3 * Vec2::Random();
      v.s[k].W_k() = 0.01 * Eigen::Matrix2d::Random();
    }
    return v;
  }();
  return in;
}

void BM_AdaptiveImpedance_Compute(benchmark::State& s) {
  const auto& in = impedance_inputs();
  timed(s,
        [&](int k) { benchmark::DoNotOptimize(impedance().compute(in.m[k], in.r[k], in.s[k])); });
}
void BM_AdaptiveImpedance_Evaluate(benchmark::State& s) {
  const auto& in = impedance_inputs();
  timed(s,
        [&](int k) { benchmark::DoNotOptimize(impedance().evaluate(in.m[k], in.r[k], in.s[k])); });
}
// Each step starts from the recorded state of its sample (a copy), so repeated iterations do not
// integrate one measurement into a drifting, eventually faulty state.
void BM_AdaptiveImpedance_Step(benchmark::State& s) {
  const auto& in = impedance_inputs();
  Impedance::State state;
  timed(s, [&](int k) {
    state = in.s[k];
    benchmark::DoNotOptimize(ictl::step(impedance(), in.m[k], in.r[k], state, 1e-3));
    benchmark::DoNotOptimize(state);
  });
}
void BM_AdaptiveImpedance_Step_Dynamic(benchmark::State& s) {
  const auto& in = impedance_inputs();
  const ictl_bench::dynamic::AdaptiveImpedance law(ring().gains, ring().K_P, ring().theta_d0);
  std::array<Eigen::VectorXd, kStates> states;
  for (int k = 0; k < kStates; ++k) {
    states[k] = in.s[k];
  }
  Eigen::VectorXd state(states[0].size()), sdot;
  timed(s, [&](int k) {
    state = states[k];  // as the library's step: from the sample's state (no allocation: same size)
    const Eigen::VectorXd u = law.evaluate(in.m[k].q, in.m[k].qd, in.m[k].x, in.m[k].fe, in.r[k].x,
                                           in.r[k].xd, in.r[k].xdd, state, sdot);
    state += 1e-3 * sdot;
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(state);
  });
}
BENCHMARK(BM_AdaptiveImpedance_Compute);
BENCHMARK(BM_AdaptiveImpedance_Evaluate);
BENCHMARK(BM_AdaptiveImpedance_Step);
BENCHMARK(BM_AdaptiveImpedance_Step_Dynamic);

template <class Robot>
ictl::SaturatingStiffnessController<Robot> stiffness_law(ictl::StiffnessForm form) {
  typename ictl::SaturatingStiffnessController<Robot>::Gains g;
  g.form = form;
  g.K_P = Vec3(1550, 1550, 1250);
  g.K_D = Vec3(100, 100, 370);
  g.T = std::is_same<Robot, ictl::Rotradi<>>::value ? Vec3(50, 150, 15) : Vec3(150, 15, 130);
  g.rule = ictl::DesignRule::remark2;
  return ictl::SaturatingStiffnessController<Robot>(robot3<Robot>(), g,
                                                    {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                                                    {SatD(3), SatD(3), SatD(32)});
}

template <class Robot>
struct StiffnessInputs {
  std::array<ictl::Measurement<double, 3, 3>, kStates> m;
  std::array<ictl::TaskReference<double, 3>, kStates> r;
};

// Two input sets: states along the paper's Test 2 run of the robot (what the law sees in use; most
// saturations in their linear range), and random states with 5 cm errors and fast motions (most
// arguments in the tanh tails, data-dependent branches mispredicted).
template <class Robot>
StiffnessInputs<Robot> make_stiffness_inputs(bool from_scenario) {
  StiffnessInputs<Robot> v;
  if (from_scenario) {
    const bool rot = std::is_same<Robot, ictl::Rotradi<>>::value;
    const auto s =
        rot ? ictl::scenarios::stiffness_t2_rotradi() : ictl::scenarios::stiffness_t2_scara();
    int k = 0, sample = 0;
    const int every = static_cast<int>(s.duration * 1000) / kStates;
    ictl::scenarios::run(s, [&](const auto&, const auto& sig) {
      if (sample++ % every == 0 && k < kStates) {
        v.m[k] = sig.measurement;
        v.r[k] = sig.reference;
        ++k;
      }
    });
    return v;
  }
  const auto dx = random_vectors<3>(9, 0.05);
  for (int k = 0; k < kStates; ++k) {
    v.m[k].q = q3s[k];
    v.m[k].qd = qd3s[k];
    v.m[k].x = robot3<Robot>().position(Robot::workspace(q3s[k]));
    v.r[k].x = v.m[k].x + dx[k];
  }
  return v;
}
template <class Robot, bool FromScenario = true>
const StiffnessInputs<Robot>& stiffness_inputs() {
  static const StiffnessInputs<Robot> in = make_stiffness_inputs<Robot>(FromScenario);
  return in;
}

template <class Robot, ictl::StiffnessForm Form, bool FromScenario = true>
void BM_Stiffness_Compute(benchmark::State& s) {
  const auto law = stiffness_law<Robot>(Form);
  const auto& in = stiffness_inputs<Robot, FromScenario>();
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.compute(in.m[k], in.r[k])); });
}
template <class Robot, ictl::StiffnessForm Form>
void BM_Stiffness_Step(benchmark::State& s) {
  const auto law = stiffness_law<Robot>(Form);
  const auto& in = stiffness_inputs<Robot>();
  typename ictl::SaturatingStiffnessController<Robot>::State state;
  timed(s,
        [&](int k) { benchmark::DoNotOptimize(ictl::step(law, in.m[k], in.r[k], state, 1e-3)); });
}
template <class Robot, ictl::StiffnessForm Form, bool FromScenario = true>
void BM_Stiffness_Compute_Dynamic(benchmark::State& s) {
  const auto& in = stiffness_inputs<Robot, FromScenario>();
  const bool rot = std::is_same<Robot, ictl::Rotradi<>>::value;
  const ictl_bench::dynamic::SaturatingStiffness law{Vec3(1550, 1550, 1250),
                                                     Vec3(100, 100, 370),
                                                     Vec3(22.5, 18, 57.15),
                                                     Vec3(25, 20, 63.5),
                                                     Vec3(3, 3, 32),
                                                     stiffness_law<Robot>(Form).gains().T,
                                                     Form == ictl::StiffnessForm::spd};
  timed(s, [&](int k) {
    const Eigen::VectorXd q = in.m[k].q, qd = in.m[k].qd, x = in.m[k].x, xd = in.r[k].x;
    const Eigen::VectorXd u =
        rot ? law.evaluate(
                  q, qd, x, xd,
                  [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::rotradi_jacobian(v); },
                  [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::rotradi_gravity(v); })
            : law.evaluate(
                  q, qd, x, xd,
                  [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::scara_jacobian(v); },
                  [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::scara_gravity(v); });
    benchmark::DoNotOptimize(u);
  });
}
using Rot = ictl::Rotradi<>;
using Sca = ictl::Scara<>;
constexpr auto kSpSd = ictl::StiffnessForm::sp_sd;
constexpr auto kSpd = ictl::StiffnessForm::spd;
constexpr bool kRandom = false;
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Rot, kSpSd, kRandom)
    ->Name("BM_SpSd_Rotradi_Compute_RandomStates");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Rot, kSpSd, kRandom)
    ->Name("BM_SpSd_Rotradi_Compute_Dynamic_RandomStates");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Rot, kSpd, kRandom)
    ->Name("BM_Spd_Rotradi_Compute_RandomStates");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Rot, kSpd, kRandom)
    ->Name("BM_Spd_Rotradi_Compute_Dynamic_RandomStates");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Rot, kSpSd)->Name("BM_SpSd_Rotradi_Compute");
BENCHMARK_TEMPLATE(BM_Stiffness_Step, Rot, kSpSd)->Name("BM_SpSd_Rotradi_Step");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Rot, kSpSd)
    ->Name("BM_SpSd_Rotradi_Compute_Dynamic");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Rot, kSpd)->Name("BM_Spd_Rotradi_Compute");
BENCHMARK_TEMPLATE(BM_Stiffness_Step, Rot, kSpd)->Name("BM_Spd_Rotradi_Step");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Rot, kSpd)->Name("BM_Spd_Rotradi_Compute_Dynamic");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Sca, kSpSd)->Name("BM_SpSd_Scara_Compute");
BENCHMARK_TEMPLATE(BM_Stiffness_Step, Sca, kSpSd)->Name("BM_SpSd_Scara_Step");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Sca, kSpSd)->Name("BM_SpSd_Scara_Compute_Dynamic");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute, Sca, kSpd)->Name("BM_Spd_Scara_Compute");
BENCHMARK_TEMPLATE(BM_Stiffness_Step, Sca, kSpd)->Name("BM_Spd_Scara_Step");
BENCHMARK_TEMPLATE(BM_Stiffness_Compute_Dynamic, Sca, kSpd)->Name("BM_Spd_Scara_Compute_Dynamic");

// --- Closed-loop RK4 steps and whole scenarios
// -----------------------------------------------------

template <class Scenario>
void BM_Rk4Step(benchmark::State& state, Scenario scenario) {
  ictl::scenarios::with_loop(scenario, [&](const auto& loop, const auto& X0) {
    using State = std::decay_t<decltype(X0)>;
    auto f = [&](double t, const State& x) { return loop.derivative(t, x); };
    State X = X0;
    double t = 0;
    const double h = scenario.step;
    // Advance 0.5 s first, so the step is timed on a moving, contacting state.
    for (int k = 0; k < static_cast<int>(0.5 / h); ++k, t += h) {
      X = ictl::rk4_step(f, t, X, h);
    }
    const State start = X;
    timed(state, [&](int k) {
      if (k == 0) {
        X = start;  // stay near the same part of the run
      }
      X = ictl::rk4_step(f, t, X, h);
      benchmark::DoNotOptimize(X);
    });
  });
}
BENCHMARK_CAPTURE(BM_Rk4Step, impedance_t1_lissajous, ictl::scenarios::impedance_t1_lissajous());
BENCHMARK_CAPTURE(BM_Rk4Step, impedance_t2_ring, ictl::scenarios::impedance_t2_ring_phased());
BENCHMARK_CAPTURE(BM_Rk4Step, stiffness_t1_rotradi, ictl::scenarios::stiffness_t1_rotradi());
BENCHMARK_CAPTURE(BM_Rk4Step, stiffness_t1_scara, ictl::scenarios::stiffness_t1_scara());
BENCHMARK_CAPTURE(BM_Rk4Step, stiffness_t2_rotradi, ictl::scenarios::stiffness_t2_rotradi());

#ifdef ICTL_BENCH_HAVE_MUJOCO
// MuJoCo's RK4 step of the same arm (frictionless, as the library's loop here) under the same law:
// the law evaluated once per step (held over it) and its state advanced by ictl::step.
void BM_MujocoStep_AdaptiveImpedance(benchmark::State& state) {
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  const Impedance law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                      Impedance::Options::unclipped());
  const ictl::LissajousPath<double> path(s.x_o, s.rho, s.omega_a, s.omega_b);
  ictl_bench::mujoco::Arm mj(s.step);
  const Vec2 q0 = ictl::scenarios::initial_joints(s);
  mj.set_state(q0, Vec2::Zero());
  Impedance::MeasurementType m;
  m.q = q0;
  m.x = Arm::position(Arm::workspace(q0), Arm::table1_kinematics());
  auto c = law.initial_state(m);
  timed(state, [&](int) {
    m.q = mj.q();
    m.qd = mj.qd();
    m.x = Arm::position(Arm::workspace(m.q), Arm::table1_kinematics());
    const auto out = ictl::step(law, m, path.at(mj.time()), c, s.step);
    mj.step(out.u);
    benchmark::DoNotOptimize(out);
  });
}
BENCHMARK(BM_MujocoStep_AdaptiveImpedance);
void BM_Rk4Step_impedance_t1_frictionless(benchmark::State& state) {
  auto s = ictl::scenarios::impedance_t1_lissajous();
  s.friction = false;
  BM_Rk4Step(state, s);
}
BENCHMARK(BM_Rk4Step_impedance_t1_frictionless);
#endif

// A whole paper scenario without CSV output; sim_s/wall_s = simulated seconds per wall second.
template <class Scenario>
void BM_Scenario(benchmark::State& state, Scenario scenario) {
  long samples = 0;
  timed(state,
        [&](int) { ictl::scenarios::run(scenario, [&](const auto&, const auto&) { ++samples; }); });
  benchmark::DoNotOptimize(samples);
  state.counters["sim_s/wall_s"] = benchmark::Counter(
      scenario.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// The same run with its summary (scenarios/runner.hpp): what ictl_reproduce prints and what
// ictl.run returns from Python (the baseline of the Python module's overhead).
template <class Scenario>
void BM_ScenarioSummary(benchmark::State& state, Scenario scenario) {
  std::size_t rows = 0;
  timed(state, [&](int) {
    rows += ictl::scenarios::run_summarized(scenario, ictl::scenarios::RunSettings{},
                                            [](const auto&, const auto&) {})
                .rows;
  });
  benchmark::DoNotOptimize(rows);
}
#define ICTL_SCENARIO_BENCH(name)                                      \
  BENCHMARK_CAPTURE(BM_Scenario, name, ictl::scenarios::name())        \
      ->Unit(benchmark::kMillisecond)                                  \
      ->MinTime(1.0);                                                  \
  BENCHMARK_CAPTURE(BM_ScenarioSummary, name, ictl::scenarios::name()) \
      ->Unit(benchmark::kMillisecond)                                  \
      ->MinTime(1.0)
ICTL_SCENARIO_BENCH(impedance_t1_lissajous);
ICTL_SCENARIO_BENCH(impedance_t2_ring);
ICTL_SCENARIO_BENCH(impedance_t2_ring_phased);
ICTL_SCENARIO_BENCH(stiffness_t1_rotradi);
ICTL_SCENARIO_BENCH(stiffness_t1_scara);
ICTL_SCENARIO_BENCH(stiffness_t2_rotradi);
ICTL_SCENARIO_BENCH(stiffness_t2_scara);
ICTL_SCENARIO_BENCH(stiffness_t3a_rotradi);
ICTL_SCENARIO_BENCH(stiffness_t3b_rotradi);

// How the cost of a run grows with simulated duration and step: [AI] Test 1 at durations 2.5-10 s
// and steps 1e-4 to 2.5e-5 s. Args: duration [ds], step [us].
void BM_ScenarioScaling(benchmark::State& state) {
  auto s = ictl::scenarios::impedance_t1_lissajous();
  s.duration = 0.1 * static_cast<double>(state.range(0));
  s.step = 1e-6 * static_cast<double>(state.range(1));
  long samples = 0;
  timed(state, [&](int) { ictl::scenarios::run(s, [&](const auto&, const auto&) { ++samples; }); });
  benchmark::DoNotOptimize(samples);
  state.counters["steps"] = s.duration / s.step;
  state.counters["ns/step"] =
      benchmark::Counter(s.duration / s.step * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ScenarioScaling)
    ->ArgsProduct({{25, 50, 100}, {100, 50, 25}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

// --- Agreement of every peer, checked before anything is timed
// ------------------------------------

void check_peers() {
  double e = 0;
  const Eigen::VectorXd d = Arm::table1_dynamics();
  for (int k = 0; k < kStates; ++k) {  // dynamic-size models
    const auto t = Arm::workspace(q2s[k]);
    e = std::max(
        e,
        (Eigen::MatrixXd(arm().inertia(t)) - ictl_bench::dynamic::arm_inertia(q2s[k], d)).norm());
    e = std::max(e, (Eigen::VectorXd(arm().coriolis(t, qd2s[k])) -
                     ictl_bench::dynamic::arm_coriolis(q2s[k], qd2s[k], d))
                        .norm());
    e = std::max(
        e,
        (Eigen::VectorXd(arm().gravity(t)) - ictl_bench::dynamic::arm_gravity(q2s[k], d)).norm());
  }
  if (e > 1e-12) {
    disagree("dynamic-size 2-DOF model", e);
  }

  const auto& in = impedance_inputs();  // dynamic-size adaptive impedance law
  const ictl_bench::dynamic::AdaptiveImpedance dyn(ring().gains, ring().K_P, ring().theta_d0);
  e = 0;
  for (int k = 0; k < kStates; ++k) {
    Eigen::VectorXd sdot;
    const Eigen::VectorXd u = dyn.evaluate(in.m[k].q, in.m[k].qd, in.m[k].x, in.m[k].fe, in.r[k].x,
                                           in.r[k].xd, in.r[k].xdd, in.s[k], sdot);
    const auto out = impedance().evaluate(in.m[k], in.r[k], in.s[k]);
    e = std::max(e, (u - Eigen::VectorXd(out.u)).norm() / (1 + out.u.norm()));
    e = std::max(e, (sdot - Eigen::VectorXd(out.state_dot)).norm() / (1 + out.state_dot.norm()));
  }
  if (e > 1e-10) {
    disagree("dynamic-size adaptive impedance law", e);
  }

  e = 0;  // dynamic-size stiffness laws
  for (auto form : {kSpSd, kSpd}) {
    const auto rot = stiffness_law<Rot>(form);
    const auto sca = stiffness_law<Sca>(form);
    auto dyn = [&](const Vec3& T) {
      return ictl_bench::dynamic::SaturatingStiffness{Vec3(1550, 1550, 1250),
                                                      Vec3(100, 100, 370),
                                                      Vec3(22.5, 18, 57.15),
                                                      Vec3(25, 20, 63.5),
                                                      Vec3(3, 3, 32),
                                                      T,
                                                      form == kSpd};
    };
    const auto dyn_r = dyn(rot.gains().T), dyn_c = dyn(sca.gains().T);
    for (int k = 0; k < kStates; ++k) {
      const auto& ir = k % 2 ? stiffness_inputs<Rot>() : stiffness_inputs<Rot, false>();
      const auto& is = k % 2 ? stiffness_inputs<Sca>() : stiffness_inputs<Sca, false>();
      const Eigen::VectorXd ur = dyn_r.evaluate(
          ir.m[k].q, ir.m[k].qd, ir.m[k].x, ir.r[k].x,
          [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::rotradi_jacobian(v); },
          [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::rotradi_gravity(v); });
      const Eigen::VectorXd us = dyn_c.evaluate(
          is.m[k].q, is.m[k].qd, is.m[k].x, is.r[k].x,
          [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::scara_jacobian(v); },
          [](const Eigen::VectorXd& v) { return ictl_bench::dynamic::scara_gravity(v); });
      e = std::max(e, (ur - Eigen::VectorXd(rot.compute(ir.m[k], ir.r[k]))).norm());
      e = std::max(e, (us - Eigen::VectorXd(sca.compute(is.m[k], is.r[k]))).norm());
    }
  }
  if (e > 1e-10) {
    disagree("dynamic-size stiffness law", e);
  }

#ifdef ICTL_BENCH_HAVE_KDL
  {
    const Arm::DynParams theta = ictl_bench::ArmBodies().theta_d();
    e = 0;
    for (int k = 0; k < kStates; ++k) {
      Eigen::Matrix2d M;
      Vec2 c, g;
      kdl_arm().inertia(q2s[k], M);
      kdl_arm().coriolis(q2s[k], qd2s[k], c);
      kdl_arm().gravity(q2s[k], g);
      const auto t = Arm::workspace(q2s[k]);
      e = std::max({e, (M - Arm::inertia(t, theta)).norm(),
                    (c - Arm::coriolis(t, qd2s[k], theta)).norm(),
                    (g - Arm::gravity(t, theta)).norm()});
      Eigen::Matrix3d M3;
      Vec3 c3, g3;
      kdl_rotradi().inertia(q3s[k], M3);
      kdl_rotradi().coriolis(q3s[k], qd3s[k], c3);
      kdl_rotradi().gravity(q3s[k], g3);
      const auto t3 = Rot::workspace(q3s[k]);
      e = std::max({e, (M3 - rotradi().inertia(t3)).norm(),
                    (c3 - rotradi().coriolis(t3, qd3s[k])).norm(),
                    (g3 - rotradi().gravity(t3)).norm()});
    }
    if (e > 1e-10) {
      disagree("Orocos KDL", e);
    }
    std::printf("peers agree: KDL M, C qd, g to %.2g\n", e);
  }
#endif
#ifdef ICTL_BENCH_HAVE_MUJOCO
  {
    // MuJoCo's arm: M and C qd + g equal the closed form from the same link data, and one mj_step
    // equals one RK4 step of the library's plant under the same held torque.
    const ictl_bench::ArmBodies b;
    const Arm plant(Arm::table1_kinematics(), b.theta_d(), Arm::Friction());
    const double h = 1e-4;
    ictl_bench::mujoco::Arm mj(h, b);
    double em = 0, es = 0;
    for (int k = 0; k < kStates; ++k) {
      Eigen::Matrix2d M;
      Vec2 bias;
      mj.set_state(q2s[k], qd2s[k]);
      mj.dynamics(M, bias);
      const auto t = Arm::workspace(q2s[k]);
      em = std::max({em, (M - plant.inertia(t)).norm(),
                     (bias - plant.coriolis(t, qd2s[k]) - plant.gravity(t)).norm()});
      const Vec2 tau = 10.0 * fe2s[k];
      mj.set_state(q2s[k], qd2s[k]);
      mj.step(tau);
      Eigen::Vector4d y;
      y << q2s[k], qd2s[k];
      auto f = [&](double, const Eigen::Vector4d& z) {
        Eigen::Vector4d dz;
        dz << z.tail<2>(), ictl::forward_dynamics(plant, Arm::workspace(z.head<2>()), z.tail<2>(),
                                                  tau, Vec2::Zero());
        return dz;
      };
      y = ictl::rk4_step(f, 0.0, y, h);
      es = std::max({es, (mj.q() - y.head<2>()).norm(), (mj.qd() - y.tail<2>()).norm()});
    }
    if (em > 1e-9) {
      disagree("MuJoCo's M and bias force", em);
    }
    if (es > 1e-9) {
      disagree("MuJoCo's RK4 step", es);
    }
    std::printf("peers agree: MuJoCo M and bias to %.2g, one RK4 step to %.2g\n", em, es);
  }
#endif
}

// Google Benchmark's memory manager, fed by the same process-wide counter: its extra run of each
// benchmark reports allocs_per_iter in the JSON output.
class CountingMemoryManager : public benchmark::MemoryManager {
 public:
  void Start() override { start_ = ictl_support::allocations(); }
  void Stop(Result& result) override {
    result.num_allocs = ictl_support::allocations() - start_;
    result.max_bytes_used = 0;
  }
  void Stop(Result* result) override { Stop(*result); }

 private:
  std::int64_t start_ = 0;
};

}  // namespace

#ifdef ICTL_BENCH_HAVE_CHAIN
namespace ictl_bench {
void check_chain_peers();  // bench_chain.cpp
}
#endif

int main(int argc, char** argv) try {
  check_peers();
#ifdef ICTL_BENCH_HAVE_CHAIN
  ictl_bench::check_chain_peers();
#endif
  CountingMemoryManager memory;
  benchmark::RegisterMemoryManager(&memory);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ictl_bench: %s\n", e.what());
  return 1;
}
