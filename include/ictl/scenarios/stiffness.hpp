// The interaction tests of [SS] Section 5.2 as plain data: every value the paper gives, and the
// choices it leaves open, each with the reason (see docs/reproduction.md).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/environment/plane.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#include "ictl/saturation/functions.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/simulate.hpp"
#include "ictl/trajectories/waypoints.hpp"

namespace ictl::scenarios {

struct StiffnessScenario {
  using Vec3 = Eigen::Vector3d;
  enum class Robot { rotradi, scara };

  std::string name;
  Robot robot = Robot::rotradi;
  Vec3 q0 = Vec3::Zero();  ///< initial joint position [rad, rad, rad or m]

  /// Reference: the set point x_d (Test 1, no waypoints), or the path from `start` through the
  /// waypoints, each reached in its duration (Tests 2-3).
  Vec3 start = Vec3::Zero();
  Vec3 desired = Vec3::Zero();
  std::vector<Vec3> waypoints;
  std::vector<double> durations;

  StiffnessForm form = StiffnessForm::sp_sd;
  Vec3 K_P = Vec3::Zero(), K_D = Vec3::Zero();
  Vec3 M_P = Vec3::Zero(), M_D = Vec3::Zero();
  double L_ratio = 0.9;                   ///< L_Pj = 0.9 M_Pj
  Vec3 T = Vec3::Zero();                  ///< actuator limits
  DesignRule rule = DesignRule::remark2;  ///< the paper's gains meet (22) only in this reading

  // The surface: a point on it, its normal towards the robot, its stiffness.
  Vec3 plane_point = Vec3::Zero();
  Vec3 plane_normal = Vec3::UnitZ();
  double k_e = 10000.0;

  double duration = 5.0;
  /// Tests 2-3: how long the last waypoint is held after the path ends (unstated; long enough for
  /// the arm to come to rest, so the equilibrium (26) can be read off at rest).
  double hold = 2.0;
  double step = 1e-4;
  bool coulomb_friction = true;  ///< the SCARA's Coulomb levels in the plant (ROTRADI has none)
  /// The robot as an ictl::ChainModel built from its bodies (models/chain/paper_robots.hpp), for
  /// both the plant and the law, instead of its closed form: the same model to round-off.
  bool chain = false;

  bool tracking() const { return !waypoints.empty(); }
  /// When x_d reaches its last waypoint (0 for a set point).
  double path_end() const {
    double t = 0;
    for (double d : durations) {
      t += d;
    }
    return t;
  }
};

namespace detail {

inline Eigen::Vector3d degrees(double a, double b, double c) {
  return Eigen::Vector3d(a, b, c) * (M_PI / 180.0);
}

// [SS] Test 1 points, shared by both robots.
inline const Eigen::Vector3d& test1_start() {
  static const Eigen::Vector3d x(0.2881, 0.4248, -0.4108);
  return x;
}
inline const Eigen::Vector3d& test1_desired() {
  static const Eigen::Vector3d x(0.2881, 0.4483, -0.4755);
  return x;
}

// The surface between the initial and the desired point (unstated in the paper): through their
// midpoint, normal to the line joining them. For Test 1 that line is 20.0 degrees from the
// vertical, so the plane is inclined 20 degrees to the horizontal, as the paper states; for Tests
// 2-3 the line of the first segment is vertical and the plane horizontal.
inline void place_surface_between(StiffnessScenario& s, const Eigen::Vector3d& from,
                                  const Eigen::Vector3d& to) {
  s.plane_point = 0.5 * (from + to);
  s.plane_normal = (from - to).normalized();
}

inline void rotradi_test1_saturations(StiffnessScenario& s) {
  s.M_P = {25, 20, 63.5};
  s.M_D = {3, 3, 32};
  s.T = {50, 150, 15};
}

inline void scara_limits(StiffnessScenario& s) {
  s.M_P = {25, 20, 63.5};
  s.M_D = {3, 3, 32};
  s.T = {150, 15, 130};
}

// [SS] Test 2 path from `start`: down to z = -0.5 m in 1 s, then two 5 s segments.
inline void test2_path(StiffnessScenario& s, const Eigen::Vector3d& start,
                       const Eigen::Vector3d& shift) {
  s.start = start;
  s.waypoints = {Eigen::Vector3d(0.2881, 0.4248, -0.5000) + shift,
                 Eigen::Vector3d(0.3181, 0.3248, -0.5000) + shift,
                 Eigen::Vector3d(0.3481, 0.4248, -0.5000) + shift};
  s.durations = {1.0, 5.0, 5.0};
  s.desired = s.waypoints.back();
  place_surface_between(s, start, s.waypoints.front());
  s.duration = 11.0 + s.hold;
}

}  // namespace detail

/// [SS] Test 1 on ROTRADI: regulation to a point beyond the inclined surface.
inline StiffnessScenario stiffness_t1_rotradi() {
  StiffnessScenario s;
  s.name = "stiffness_t1_rotradi";
  s.robot = StiffnessScenario::Robot::rotradi;
  s.q0 = detail::degrees(-5, 95, -95);
  s.start = detail::test1_start();
  s.desired = detail::test1_desired();
  detail::place_surface_between(s, s.start, s.desired);
  detail::rotradi_test1_saturations(s);
  s.K_P = {1550, 1550, 1250};
  s.K_D = {100, 100, 370};
  s.duration = 5.0;
  return s;
}

/// [SS] Test 1 on the SCARA.
inline StiffnessScenario stiffness_t1_scara() {
  StiffnessScenario s = stiffness_t1_rotradi();
  s.name = "stiffness_t1_scara";
  s.robot = StiffnessScenario::Robot::scara;
  s.q0 = Eigen::Vector3d(111.08 * M_PI / 180.0, -110.46 * M_PI / 180.0, 0.56);
  detail::scara_limits(s);
  s.K_P = {750, 750, 700};
  s.K_D = {150, 150, 1900};
  return s;
}

/// [SS] Test 2 on ROTRADI: the three-segment path on the horizontal surface, K_P raised.
inline StiffnessScenario stiffness_t2_rotradi() {
  StiffnessScenario s = stiffness_t1_rotradi();
  s.name = "stiffness_t2_rotradi";
  detail::test2_path(s, detail::test1_start(), Eigen::Vector3d::Zero());
  s.K_P = {10550, 10550, 1250};
  return s;
}

/// [SS] Test 2 on the SCARA (its Test 1 gains).
inline StiffnessScenario stiffness_t2_scara() {
  StiffnessScenario s = stiffness_t1_scara();
  s.name = "stiffness_t2_scara";
  detail::test2_path(s, detail::test1_start(), Eigen::Vector3d::Zero());
  return s;
}

/// [SS] Test 3a: Test 2 on ROTRADI starting near the singularity, q(0) = [-5, 55, -85] deg. That
/// start lies 15 cm below Test 2's surface, so the path and the surface are moved with the start
/// (the same path relative to where the arm starts; docs/reproduction.md).
inline StiffnessScenario stiffness_t3a_rotradi() {
  StiffnessScenario s = stiffness_t2_rotradi();
  s.name = "stiffness_t3a_rotradi";
  s.q0 = detail::degrees(-5, 55, -85);
  const Rotradi<double> arm;
  const Eigen::Vector3d x0 = arm.position(Rotradi<double>::workspace(s.q0));
  detail::test2_path(s, x0, x0 - detail::test1_start());
  return s;
}

/// [SS] Test 3b: Test 2 on ROTRADI with T2 = 125 N m and the gains of Test 3b.
inline StiffnessScenario stiffness_t3b_rotradi() {
  StiffnessScenario s = stiffness_t2_rotradi();
  s.name = "stiffness_t3b_rotradi";
  s.T = {50, 125, 15};
  s.M_P = {21, 19, 42};
  s.M_D = {3, 3, 25};
  s.K_P = {10550, 15550, 1350};
  s.K_D = {100, 100, 370};
  return s;
}

template <class Controller>
using SameController = Controller;

/// Builds the closed loop of scenario s (actuator saturation (2) in the plant) and calls
/// f(loop, X0) with it and its initial state. `Variant` wraps the controller type (tests use it to
/// run a deliberately broken law through the same loop).
template <template <class> class Variant = SameController, class F>
void with_loop(const StiffnessScenario& s, F&& f) {
  using Sat = LinearTanhSaturation<double>;
  using SatD = HardSaturation<double>;
  const std::array<Sat, 3> s_P = {Sat(s.L_ratio * s.M_P(0), s.M_P(0)),
                                  Sat(s.L_ratio * s.M_P(1), s.M_P(1)),
                                  Sat(s.L_ratio * s.M_P(2), s.M_P(2))};              // (34)
  const std::array<SatD, 3> s_D = {SatD(s.M_D(0)), SatD(s.M_D(1)), SatD(s.M_D(2))};  // (35)
  const PlaneSurface<double, 3> surface(s.plane_point, s.plane_normal, s.k_e);

  auto go = [&](const auto& robot, const auto& trajectory) {
    using Robot = std::decay_t<decltype(robot)>;
    using Controller = Variant<SaturatingStiffnessController<Robot, Sat, SatD>>;
    using Loop =
        ClosedLoop<Robot, Controller, PlaneSurface<double, 3>, std::decay_t<decltype(trajectory)>>;
    typename Controller::Gains g;
    g.form = s.form;
    g.K_P = s.K_P;
    g.K_D = s.K_D;
    g.T = s.T;
    g.rule = s.rule;
    typename Loop::Options options;
    options.torque_limit = s.T;  // (2)
    const Loop loop(robot, Controller(robot, g, s_P, s_D), surface, trajectory, options);
    f(loop, loop.initial_state(s.q0, Eigen::Vector3d::Zero()));
  };
  auto with_robot = [&](const auto& trajectory) {
    if (s.chain) {
      ChainDescription d =
          s.robot == StiffnessScenario::Robot::rotradi ? chains::rotradi() : chains::scara();
      for (auto& j : d.joints) {
        j.coulomb = s.coulomb_friction ? j.coulomb : 0.0;
      }
      go(ChainModel<double, 3>(d), trajectory);
    } else if (s.robot == StiffnessScenario::Robot::rotradi) {
      go(Rotradi<double>(), trajectory);
    } else {
      Scara<double>::Parameters theta = Scara<double>::paper_parameters();
      if (!s.coulomb_friction) {
        theta(5) = theta(7) = theta(9) = 0.0;  // theta_6, theta_8, theta_10
      }
      go(Scara<double>(theta), trajectory);
    }
  };
  // A set point is the path that holds it (x_d exact, x_d-dot zero): one trajectory type, so
  // every caller instantiates three loops, not six.
  if (s.tracking()) {
    with_robot(PiecewiseLinearPath<double, 3>(s.start, s.waypoints, s.durations));
  } else {
    with_robot(PiecewiseLinearPath<double, 3>::hold(s.desired));
  }
}

/// Simulates scenario s (RK4 at s.step for s.duration), calling observer(loop, signals) every 1 ms.
template <template <class> class Variant = SameController, class Observer>
void run(const StiffnessScenario& s, Observer&& observer) {
  SimulationSettings settings;
  settings.step = s.step;
  settings.duration = s.duration;
  with_loop<Variant>(s, [&](const auto& loop, const auto& X0) {
    using State = std::decay_t<decltype(X0)>;
    simulate(loop, X0, settings,
             [&](double t, const State& X) { observer(loop, loop.signals(t, X)); });
  });
}

}  // namespace ictl::scenarios
