// Real-time safety: no heap allocation at all (malloc, calloc, realloc, aligned allocation or any
// operator new, counted process-wide) in the real-time and simulation paths: every model function,
// each controller's evaluate, compute and fixed-period step, one closed-loop RK4 step, and whole
// paper scenarios run without CSV output.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "ictl/ictl.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "support/allocation_counter.hpp"

namespace {

using ictl_support::AllocationScope;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Keeps results alive so the optimiser cannot drop the calls being counted.
template <class T>
void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

TEST(NoAllocation, CounterSeesEveryKindOfAllocation) {
  // The guard itself must catch what it claims to: operator new, malloc, and a dynamic Eigen
  // matrix.
  {
    AllocationScope scope;
    auto* p = new int(3);
    keep(p);
    delete p;
    EXPECT_EQ(scope.count(), 1);
  }
#ifndef ICTL_COUNT_NEW_ONLY  // under the sanitizers, malloc belongs to them
                             // (allocation_counter.cpp)
  {
    AllocationScope scope;
    void* p = std::malloc(64);
    keep(p);
    std::free(p);
    EXPECT_EQ(scope.count(), 1);
  }
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC  // there Eigen itself would stop the test at the allocation
  {
    AllocationScope scope;
    Eigen::MatrixXd m(7, 7);
    keep(m);
    EXPECT_GE(scope.count(), 1);
  }
#endif
  {
    AllocationScope scope;
    std::vector<double> v(10);
    keep(v);
    EXPECT_EQ(scope.count(), 1);
  }
}

TEST(NoAllocation, TwoLinkArmModelFunctions) {
  using Arm = ictl::TwoLinkArm<double>;
  const Arm arm;
  const Vec2 q(0.3, 1.1), qd(0.5, -0.7), qdd(2.0, 1.0), fe(1.0, -2.0);
  AllocationScope scope;
  const auto t = Arm::workspace(q);
  keep(Arm::position(t, arm.kinematic_parameters()));
  keep(Arm::jacobian(t, arm.kinematic_parameters()));
  keep(Arm::jacobian_dot_qdot(t, qd, arm.kinematic_parameters()));
  keep(Arm::inertia(t, arm.dynamic_parameters()));
  keep(Arm::coriolis(t, qd, arm.dynamic_parameters()));
  keep(Arm::gravity(t, arm.dynamic_parameters()));
  keep(Arm::kinematic_regressor(t, qd));
  keep(Arm::dynamic_regressor(t, qd, qdd));
  keep(Arm::contact_regressor(t, fe));
  keep(Arm::inverse_kinematics(Vec2(0.45, -0.45), arm.kinematic_parameters(),
                               ictl::Elbow::positive));
  keep(arm.friction().sliding_torque(qd));
  keep(ictl::forward_dynamics(arm, t, qd, Vec2(10, 1), fe));
  keep(ictl::forward_dynamics(arm, t, Vec2(1e-4, 0), Vec2(10, 1), fe));  // stick-slip branch
  EXPECT_EQ(scope.count(), 0);
}

template <class Robot>
void expect_robot_allocation_free(const Robot& r) {
  const Vec3 q(0.3, 1.1, -0.4), qd(0.5, -0.7, 0.2);
  AllocationScope scope;
  const auto t = r.workspace(q);
  keep(r.position(t));
  keep(r.jacobian(t));
  keep(r.inertia(t));
  keep(r.coriolis_matrix(t, qd));
  keep(r.coriolis(t, qd));
  keep(r.gravity(t));
  keep(r.gravity_bound());
  keep(r.jacobian_bound());
  keep(ictl::forward_dynamics(r, t, qd, Vec3(1, 2, 3), Vec3(0, 0, -5)));
  keep(ictl::forward_dynamics(r, t, Vec3::Zero(), Vec3(1, 2, 3), Vec3(0, 0, -5)));
  EXPECT_EQ(scope.count(), 0);
}

TEST(NoAllocation, ScaraAndRotradiModelFunctions) {
  expect_robot_allocation_free(ictl::Scara<>());
  expect_robot_allocation_free(ictl::Rotradi<>());
}

TEST(NoAllocation, SaturationFunctions) {
  const ictl::LinearTanhSaturation<> a(2.7, 3.0);
  const ictl::TanhSaturation<> b(3.0);
  const ictl::HardSaturation<> c(3.0);
  AllocationScope scope;
  double sum = 0;
  for (double s : {-1e300, -5.0, 0.0, 2.9, 1e300}) {
    sum += a(s) + a.derivative(s) + a.integral(s) + b(s) + b.derivative(s) + b.integral(s) + c(s) +
           c.derivative(s) + c.integral(s);
  }
  sum += a.inverse(2.95) + b.inverse(2.0);
  keep(sum);
  EXPECT_EQ(scope.count(), 0);
}

TEST(NoAllocation, AdaptiveImpedanceEvaluateComputeAndStep) {
  using Arm = ictl::TwoLinkArm<double>;
  const auto s = ictl::scenarios::impedance_t2_ring();
  for (auto src : {ictl::AccelerationSource::filtered, ictl::AccelerationSource::measured}) {
    using Law = ictl::AdaptiveImpedanceController<Arm>;
    const Law law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0, src,
                  Law::Options::unclipped());
    const ictl::AdaptiveImpedanceController<Arm, ictl::TanhPotential<double, 2>> tanh_law(
        Arm(), ictl::TanhPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0, src,
        Law::Options::unclipped());
    ictl::Measurement<double, 2, 2> m;
    m.q = Vec2(0.2, 0.9);
    m.qd = Vec2(0.1, -0.3);
    m.x = Vec2(0.5, -0.64);
    m.fe = Vec2(1.0, 0.5);
    ictl::TaskReference<double, 2> ref;
    ref.x = Vec2(0.5, -0.65);
    AllocationScope scope;
    auto state = law.initial_state(m);
    keep(law.evaluate(m, ref, state));
    keep(law.compute(m, ref, state));
    keep(ictl::step(law, m, ref, state, 1e-3));
    keep(law.lyapunov(law.evaluate(m, ref, state), state, Arm::table1_dynamics(),
                      Arm::table1_kinematics()));
    auto state2 = tanh_law.initial_state(m);
    keep(ictl::step(tanh_law, m, ref, state2, 1e-3));
    m.q(1) = 0.0;  // singular J^: the fault path
    keep(law.evaluate(m, ref, state));
    EXPECT_EQ(scope.count(), 0);
  }
}

TEST(NoAllocation, SaturatingStiffnessEvaluateComputeAndStep) {
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  for (auto form : {ictl::StiffnessForm::sp_sd, ictl::StiffnessForm::spd}) {
    ictl::SaturatingStiffnessController<ictl::Rotradi<>>::Gains g;
    g.form = form;
    g.K_P = Vec3(1550, 1550, 1250);
    g.K_D = Vec3(100, 100, 370);
    g.T = Vec3(50, 150, 15);
    g.rule = ictl::DesignRule::remark2;
    const ictl::SaturatingStiffnessController<ictl::Rotradi<>> law(
        ictl::Rotradi<>(), g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
        {SatD(3), SatD(3), SatD(32)});
    const ictl::PlaneSurface<double, 3> plane(Vec3(0.29, 0.44, -0.44), Vec3(0, -0.34, 0.94), 1e4);
    ictl::Measurement<double, 3, 3> m;
    m.q = Vec3(-0.1, 1.6, -1.6);
    m.qd = Vec3(0.1, 0.2, -0.3);
    m.x = ictl::Rotradi<>().position(ictl::Rotradi<>::workspace(m.q));
    ictl::TaskReference<double, 3> ref;
    ref.x = Vec3(0.2881, 0.4483, -0.4755);
    AllocationScope scope;
    auto state = law.initial_state(m);
    keep(law.evaluate(m, ref, state));
    keep(law.compute(m, ref));
    keep(ictl::step(law, m, ref, state, 1e-3));
    keep(law.lyapunov(m, ref, law.evaluate(m, ref, state), plane));
    keep(law.equilibrium(plane, ref.x));
    EXPECT_EQ(scope.count(), 0);
  }
}

template <class Loop>
void expect_rk4_step_allocation_free(const Loop& loop, const typename Loop::State& X) {
  AllocationScope scope;
  const auto next = ictl::rk4_step(
      [&](double t, const typename Loop::State& x) { return loop.derivative(t, x); }, 0.1, X, 1e-4);
  keep(next);
  keep(loop.signals(0.1, next));
  EXPECT_EQ(scope.count(), 0);
}

TEST(NoAllocation, OneClosedLoopRk4StepOfEachScenarioKind) {
  {
    const auto s = ictl::scenarios::impedance_t2_ring();
    using Arm = ictl::TwoLinkArm<double>;
    using Law = ictl::AdaptiveImpedanceController<Arm>;
    using Loop = ictl::ClosedLoop<Arm, Law, ictl::RingSurface<double>, ictl::CirclePath<double>>;
    const Loop loop(Arm(),
                    Law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0,
                        Law::Options::unclipped()),
                    ictl::RingSurface<double>(s.x_o, s.rho_e, s.k_e),
                    ictl::CirclePath<double>(s.x_o, s.rho, s.omega_a));
    expect_rk4_step_allocation_free(
        loop, loop.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero()));
    // The proof's loop, with the algebraic loop in qdd solved.
    Loop::Options opt;
    opt.measured_acceleration = true;
    const Loop ideal(Arm(Arm::table1_kinematics(), Arm::table1_dynamics(), Arm::Friction()),
                     Law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0,
                         s.theta_k0, ictl::AccelerationSource::measured, Law::Options::unclipped()),
                     ictl::RingSurface<double>(s.x_o, s.rho_e, s.k_e),
                     ictl::CirclePath<double>(s.x_o, s.rho, s.omega_a), opt);
    expect_rk4_step_allocation_free(
        ideal, ideal.initial_state(ictl::scenarios::initial_joints(s), Vec2::Zero()));
  }
  {
    const auto s = ictl::scenarios::stiffness_t2_scara();
    using Sat = ictl::LinearTanhSaturation<double>;
    using SatD = ictl::HardSaturation<double>;
    using Law = ictl::SaturatingStiffnessController<ictl::Scara<>>;
    using Path = ictl::PiecewiseLinearPath<double, 3>;
    using Loop = ictl::ClosedLoop<ictl::Scara<>, Law, ictl::PlaneSurface<double, 3>, Path>;
    Law::Gains g;
    g.K_P = s.K_P;
    g.K_D = s.K_D;
    g.T = s.T;
    g.rule = s.rule;
    Loop::Options opt;
    opt.torque_limit = s.T;
    const Loop loop(ictl::Scara<>(),
                    Law(ictl::Scara<>(), g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                        {SatD(3), SatD(3), SatD(32)}),
                    ictl::PlaneSurface<double, 3>(s.plane_point, s.plane_normal, s.k_e),
                    Path(s.start, s.waypoints, s.durations), opt);
    expect_rk4_step_allocation_free(loop, loop.initial_state(s.q0, Vec3::Zero()));
  }
}

TEST(NoAllocation, WholeScenarioRunsWithoutCsv) {
  // Scenario data (names, waypoint lists) are built before the count starts; the run itself,
  // construction of its loop included, allocates nothing.
  const auto impedance = std::vector<ictl::scenarios::ImpedanceScenario>{
      ictl::scenarios::impedance_t1_lissajous(), ictl::scenarios::impedance_t2_ring_phased()};
  const auto stiffness = std::vector<ictl::scenarios::StiffnessScenario>{
      ictl::scenarios::stiffness_t1_scara(), ictl::scenarios::stiffness_t2_rotradi(),
      ictl::scenarios::stiffness_t3a_rotradi()};
  for (const auto& s : impedance) {
    long samples = 0;
    AllocationScope scope;
    ictl::scenarios::run(s, [&](const auto&, const auto&) { ++samples; });
    EXPECT_EQ(scope.count(), 0) << s.name;
    EXPECT_EQ(samples, 10001) << s.name;
  }
  for (const auto& s : stiffness) {
    long samples = 0;
    AllocationScope scope;
    ictl::scenarios::run(s, [&](const auto&, const auto&) { ++samples; });
    EXPECT_EQ(scope.count(), 0) << s.name;
    EXPECT_GT(samples, 5000) << s.name;
  }
}

TEST(NoAllocation, ChainModelFunctions) {
  // A 3-DOF chain with an uncertain tool translation: every function the laws and the simulator
  // call, once built.
  using Chain = ictl::ChainModel<double, 3, 3, 1>;
  const Chain c(ictl::chains::rotradi(), Eigen::Matrix3d::Identity(),
                {ictl::UncertainTranslation{"tool", Vec3(0, 0, -1)}});
  const Vec3 q(0.3, 1.1, -0.6), qd(0.5, -0.7, 0.2), qdd(2.0, 1.0, -1.0), fe(1.0, -2.0, 3.0);
  const Chain::KinParams thk(0.4);
  const Chain::DynParams thd = 0.9 * c.dynamic_parameters();
  AllocationScope scope;
  const auto w = c.workspace(q);
  keep(c.position(w));
  keep(c.jacobian(w));
  keep(c.jacobian_dot_qdot(w, qd));
  keep(c.position(w, thk));
  keep(c.jacobian(w, thk));
  keep(c.jacobian_dot_qdot(w, qd, thk));
  keep(c.kinematic_regressor(w, qd));
  keep(c.known_velocity(w, qd));
  keep(c.contact_regressor(w, fe));
  keep(c.known_contact_torque(w, fe));
  keep(c.inertia(w));
  keep(c.coriolis(w, qd));
  keep(c.gravity(w));
  keep(c.inverse_dynamics(w, qd, qdd));
  keep(c.inertia(w, thd));
  keep(c.coriolis(w, qd, thd));
  keep(c.gravity(w, thd));
  keep(c.dynamic_regressor(w, qd, qdd));
  keep(c.potential_energy(w));
  keep(ictl::forward_dynamics(c, w, qd, Vec3(1, 2, 3), fe));
  EXPECT_EQ(scope.count(), 0);
}

}  // namespace
