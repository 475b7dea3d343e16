// The two simulation tests of [AI] Section 5 as plain data: every value the paper gives, and the
// choices it leaves open, each with the reason (see docs/reproduction.md).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/potentials.hpp"
#include "ictl/environment/free_space.hpp"
#include "ictl/environment/ring.hpp"
#include "ictl/models/two_link_arm.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/simulate.hpp"
#include "ictl/trajectories/planar.hpp"

namespace ictl::scenarios {

struct ImpedanceScenario {
  using Arm = TwoLinkArm<double>;
  using Gains = AdaptiveImpedanceController<Arm>::Gains;
  using Vec2 = Arm::TaskVector;

  enum class Path { lissajous, ring };
  enum class PotentialKind { pd, tanh };

  std::string name;
  Path path = Path::lissajous;

  // Reference: Lissajous (39) or circle (41).
  Vec2 x_o = Vec2::Zero();
  double rho = 0.0;
  double omega_a = 0.0;  ///< (39); for (41) the circle's omega
  double omega_b = 0.0;  ///< (39) only
  double phase = 0.0;    ///< (41) only: 0 as printed

  // Ring (42)-(43).
  double k_e = 0.0;
  double rho_e = 0.0;

  Vec2 x0 = Vec2::Zero();  ///< initial end-effector position
  Elbow elbow = Elbow::positive;

  Arm::DynParams theta_d0 = Arm::DynParams::Zero();
  Arm::KinParams theta_k0 = Arm::KinParams::Zero();
  Vec2 K_P = Vec2::Zero();
  PotentialKind potential = PotentialKind::pd;  ///< both tests use the PD form (34)
  Gains gains{};

  // Unstated in the paper (docs/reproduction.md gives the reasons).
  double duration = 10.0;
  double step = 1e-4;        ///< step-independent from 2e-4 s down; (41) as printed needs 2e-5 s
  bool clip_torque = false;  ///< apply T = (150, 15) N m to the command
  Vec2 torque_limit = Vec2(150.0, 15.0);                   ///< T1, T2 of [AI] Section 5
  Arm::DynParams plant_dynamics = Arm::table1_dynamics();  ///< the plant's theta_d (Table 1)
  bool friction = true;                                    ///< Section 5 friction in the plant
  bool coulomb_friction = true;  ///< its Coulomb part (the viscous part stays when false)
};

/// [AI] Test 1: unconstrained tracking of the Lissajous curve (39).
inline ImpedanceScenario impedance_t1_lissajous() {
  ImpedanceScenario s;
  s.name = "impedance_t1_lissajous";
  s.path = ImpedanceScenario::Path::lissajous;
  s.x_o = {0.35, -0.4};
  s.rho = 0.25;
  s.omega_a = 3.0;
  s.omega_b = 2.0;
  s.x0 = {0.45, -0.45};
  s.theta_d0 << 2.0, 0.15, 0.15, 30.0, 1.0;
  s.theta_k0 << 0.5, 0.6;
  s.K_P = {15000.0, 15000.0};
  s.gains.K_D = {2000.0, 2000.0};
  s.gains.M_d = {2.0, 2.0};
  s.gains.Gamma_d << 2000.0, 0.007, 0.8, 200.0, 1.5;
  s.gains.Gamma_k = {1.2, 1.2};
  s.gains.Lambda_k = {50.0, 50.0};
  s.gains.lambda = 10.0;
  s.gains.lambda_a = 1.0 / 60.0;
  // "K_d and B_d are not required" without contact (f_e = 0 keeps x_fe = 0); Test 2's values,
  // which satisfy (12), stand in.
  s.gains.B_d = {50.0, 50.0};
  s.gains.K_d = {150.0, 150.0};
  return s;
}

/// [AI] Test 2: tracking the circle (41) against the rigid ring (42)-(43). `phase` = 0 is (41) as
/// printed, whose x_d(0) = (0.75, -0.4) lies a quarter turn from x(0) = (0.5, -0.64).
inline ImpedanceScenario impedance_t2_ring(double phase = 0.0) {
  ImpedanceScenario s = impedance_t1_lissajous();
  s.name = "impedance_t2_ring";
  s.path = ImpedanceScenario::Path::ring;
  s.x_o = {0.5, -0.4};
  s.rho = 0.25;
  s.omega_a = M_PI / 4.0;
  s.omega_b = 0.0;
  s.phase = phase;
  s.k_e = 5000.0;
  s.rho_e = 0.24;
  s.x0 = {0.5, -0.64};
  s.gains.B_d = {50.0, 50.0};
  s.gains.K_d = {150.0, 150.0};
  s.gains.Gamma_k = {5.0, 5.0};
  s.gains.Gamma_d << 30000.0, 0.1, 5.0, 500.0, 2.5;
  // As printed, the 35 cm initial error makes the start violent: the run is step-independent only
  // from 5e-5 s down and diverges at 1e-4 s (docs/reproduction.md); 2e-5 s leaves a factor 2.5.
  s.step = phase == 0.0 ? 2e-5 : 1e-4;
  return s;
}

/// [AI] Test 2 with (41) shifted by a phase of pi/2: x_d(0) = (0.5, -0.65), 1 cm beyond x(0) on the
/// same radius, the start that matches the text ("in contact during the whole movement").
inline ImpedanceScenario impedance_t2_ring_phased() {
  ImpedanceScenario s = impedance_t2_ring(M_PI / 2.0);
  s.name = "impedance_t2_ring_phased";
  return s;
}

/// Initial joint position: x(0) through the inverse kinematics of the true arm.
inline ImpedanceScenario::Arm::JointVector initial_joints(const ImpedanceScenario& s) {
  const auto q0 = ImpedanceScenario::Arm::inverse_kinematics(
      s.x0, ImpedanceScenario::Arm::table1_kinematics(), s.elbow);
  if (!q0) {
    throw std::invalid_argument("ictl::scenarios: " + s.name + ": x(0) is out of reach");
  }
  return *q0;
}

/// Builds the closed loop of scenario s and calls f(loop, X0) with it and its initial state.
template <class F>
void with_loop(const ImpedanceScenario& s, F&& f) {
  using Arm = ImpedanceScenario::Arm;
  Arm::Friction friction = s.friction ? Arm::section5_friction() : Arm::Friction();
  if (!s.coulomb_friction) {
    friction =
        Arm::Friction(friction.viscous(), Arm::JointVector::Zero(), Arm::JointVector::Zero());
  }
  const Arm plant(Arm::table1_kinematics(), s.plant_dynamics, friction);
  const auto q0 = initial_joints(s);

  auto go = [&](const auto& potential, const auto& environment, const auto& trajectory) {
    using Potential = std::decay_t<decltype(potential)>;
    using Controller = AdaptiveImpedanceController<Arm, Potential>;
    using Loop = ClosedLoop<Arm, Controller, std::decay_t<decltype(environment)>,
                            std::decay_t<decltype(trajectory)>>;
    typename Loop::Options options;
    if (s.clip_torque) {
      options.torque_limit = s.torque_limit;
    }
    // The law as published, unclipped: with clip_torque the plant's actuators limit it (2).
    const Loop loop(plant,
                    Controller(plant, potential, s.gains, s.theta_d0, s.theta_k0,
                               Controller::Options::unclipped()),
                    environment, trajectory, options);
    f(loop, loop.initial_state(q0, Arm::JointVector::Zero()));
  };
  auto with_path = [&](const auto& potential) {
    if (s.path == ImpedanceScenario::Path::lissajous) {
      go(potential, FreeSpace<double, 2>(),
         LissajousPath<double>(s.x_o, s.rho, s.omega_a, s.omega_b));
    } else {
      go(potential, RingSurface<double>(s.x_o, s.rho_e, s.k_e),
         CirclePath<double>(s.x_o, s.rho, s.omega_a, s.phase));
    }
  };
  if (s.potential == ImpedanceScenario::PotentialKind::pd) {
    with_path(PdPotential<double, 2>(s.K_P));
  } else {
    with_path(TanhPotential<double, 2>(s.K_P));
  }
}

/// Simulates scenario s (RK4 at s.step for s.duration), calling observer(loop, signals) at every
/// logging instant (1 ms).
template <class Observer>
void run(const ImpedanceScenario& s, Observer&& observer) {
  SimulationSettings settings;
  settings.step = s.step;
  settings.duration = s.duration;
  with_loop(s, [&](const auto& loop, const auto& X0) {
    using State = std::decay_t<decltype(X0)>;
    simulate(loop, X0, settings,
             [&](double t, const State& X) { observer(loop, loop.signals(t, X)); });
  });
}

}  // namespace ictl::scenarios
