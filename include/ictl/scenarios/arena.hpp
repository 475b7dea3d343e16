// The comparison (docs/comparison.md): the controllers users run today (the baselines of
// ictl/baselines/) and both laws of the library, on the same Panda scenes, behind the same robot
// interface (RobotTorqueInterface: gravity added by the robot, its 100 Hz low-pass and limitRate,
// what would stop it counted), in the same 1 kHz loop read through the same sensor model, on the
// library's plant or MuJoCo's, measured by the same figures (scenarios/arena_metrics.hpp).
//
// Every scene starts from rest at Franka's ready pose holding the tool (models/urdf/
// panda_tool.urdf); what the controllers know is that arm (the robot's model); the plant is that
// arm with the scene's unknown payload. Each controller tracks the scene's pose reference (the
// tool point and the tool frame); the joint impedance tracks the robot's inverse kinematics of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ictl/baselines/clip_layer.hpp"
#include "ictl/baselines/franka_cartesian_impedance.hpp"
#include "ictl/baselines/joint_impedance.hpp"
#include "ictl/baselines/operational_space.hpp"
#include "ictl/controllers/robot_interface.hpp"
#include "ictl/models/inverse_kinematics.hpp"
#include "ictl/scenarios/arena_metrics.hpp"
#include "ictl/scenarios/panda.hpp"
#include "ictl/sim/forward_dynamics.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/rk4.hpp"
#include "ictl/trajectories/space_reference.hpp"

namespace ictl::scenarios {

enum class ArenaController { ss_spsd, ss_spd, ai, franka_ci, osc, joint_impedance, clip_layer };
enum class ArenaTuning { defaults, matched };
enum class ArenaSceneKind { tracking, press, slide, impact, step };
enum class ArenaPlant { builtin, mujoco };

inline const char* arena_name(ArenaController c) {
  switch (c) {
    case ArenaController::ss_spsd:
      return "ss_spsd";
    case ArenaController::ss_spd:
      return "ss_spd";
    case ArenaController::ai:
      return "ai";
    case ArenaController::franka_ci:
      return "franka_ci";
    case ArenaController::osc:
      return "osc";
    case ArenaController::joint_impedance:
      return "joint_impedance";
    case ArenaController::clip_layer:
      return "clip_layer";
  }
  return "?";
}
inline const char* arena_name(ArenaTuning t) {
  return t == ArenaTuning::defaults ? "defaults" : "matched";
}
inline const char* arena_name(ArenaPlant p) {
  return p == ArenaPlant::builtin ? "builtin" : "mujoco";
}

inline std::vector<ArenaController> arena_controllers() {
  return {ArenaController::ss_spsd,   ArenaController::ss_spd, ArenaController::ai,
          ArenaController::franka_ci, ArenaController::osc,    ArenaController::joint_impedance,
          ArenaController::clip_layer};
}
/// The library's laws run with their own (nominal) gains only: their rows are `matched`, the
/// tuning the baselines' matched rows are matched to.
inline bool is_library_law(ArenaController c) {
  return c == ArenaController::ss_spsd || c == ArenaController::ss_spd || c == ArenaController::ai;
}
inline std::vector<ArenaTuning> arena_tunings(ArenaController c) {
  if (is_library_law(c)) {
    return {ArenaTuning::matched};
  }
  return {ArenaTuning::defaults, ArenaTuning::matched};
}

/// A scene: its reference and contact, and what the loop does.
struct ArenaScene {
  std::string name;
  ArenaSceneKind kind = ArenaSceneKind::tracking;
  double duration = 8.0;
  double table_offset = 0;  ///< the true table's height above the one assumed [m]
  double impact_speed = 0;  ///< the reference's speed into the table (impact) [m/s]
  double payload = 0;       ///< a mass at the payload's place no controller knows [kg]
  bool jitter = false;      ///< tick lengths 1 ms +- 0.2 ms and one missed tick at 1 s
};

/// The nine scenes of docs/comparison.md.
inline std::vector<ArenaScene> arena_scenes() {
  std::vector<ArenaScene> v;
  auto add = [&](std::string name, ArenaSceneKind kind, double duration) -> ArenaScene& {
    ArenaScene s;
    s.name = std::move(name);
    s.kind = kind;
    s.duration = duration;
    v.push_back(s);
    return v.back();
  };
  add("tracking", ArenaSceneKind::tracking, 8.0);
  add("press_high", ArenaSceneKind::press, 5.0).table_offset = 0.02;
  add("press_low", ArenaSceneKind::press, 5.0).table_offset = -0.02;
  add("slide", ArenaSceneKind::slide, 8.0);
  add("impact_025", ArenaSceneKind::impact, 3.0).impact_speed = 0.25;
  add("impact_050", ArenaSceneKind::impact, 3.0).impact_speed = 0.5;
  add("step", ArenaSceneKind::step, 4.0);
  add("payload", ArenaSceneKind::tracking, 8.0).payload = 2.0;
  add("jitter", ArenaSceneKind::tracking, 8.0).jitter = true;
  return v;
}

/// The laws' nominal gains (the Panda scenarios', scenarios/panda.hpp) and the scenes' geometry.
struct ArenaNominal {
  double K_x = 1000, D_x = 60;      ///< translational stiffness [N/m] and damping [N s/m]
  double K_r = 60, D_r = 4;         ///< rotational stiffness [N m/rad] and damping [N m s/rad]
  double drop = 0.05;               ///< the assumed table below the start [m]
  double depth = 0.005;             ///< x_d below the assumed surface [m]
  double k_e = 1e4;                 ///< the table's stiffness [N/m]
  double radius = 0.1, turn = 4.0;  ///< the tracking circle: radius [m], period [s]
  double slide = 0.15;              ///< the slide's stroke along y [m]
  double step = 0.4;                ///< the step of x_d along y [m]
  double step_rotation = M_PI / 2;  ///< and of the orientation about z [rad]
  double step_time = 0.5;           ///< when it steps [s]
  /// The rotor inertia reflected to each joint [kg m^2], in the plant and in the robot's model:
  /// not published for the Panda; k_r^2 I_rotor of a harmonic drive (k_r ~ 100, I_rotor ~ 1e-5
  /// kg m^2) is of this order, and without it the bare wrist links (~0.01 kg m^2) make the
  /// published joint damping of B3 and B4 unstable at 1 kHz behind the 100 Hz filter, which the
  /// real robot is not.
  double armature = 0.1;
  /// The robot's low-pass (libfranka's default 100 Hz; 1000: off).
  double cutoff_frequency = 100;
  /// Scales every controller's stiffness and damping (the stress map; 1: the scenes' gains).
  double gain_scale = 1.0;
  /// The sensor model of every run (not identified: the orders of a Panda's readings): encoder
  /// rounding 1e-5 rad, noise 5e-6 rad on q, 1e-3 rad/s on qd, 0.5 N on the contact force.
  SensorLevels sensor = [] {
    SensorLevels l;
    l.q_noise = 5e-6;
    l.encoder = 1e-5;
    l.qd_noise = 1e-3;
    l.fe_noise = 0.5;
    return l;
  }();
};

/// The scene's pose reference: the tool point's SpaceReference and the tool frame's orientation,
/// both held until step_time and then stepped by (dx, rotation) for the step scene.
class ArenaReference {
 public:
  ArenaReference(SpaceReference<double> position, const Eigen::Quaterniond& q0)
      : position_(std::move(position)), q0_(q0.normalized()), q1_(q0_) {}
  ArenaReference& stepped(const Eigen::Vector3d& dx, const Eigen::Quaterniond& q1, double t) {
    dx_ = dx;
    q1_ = q1.normalized();
    t_step_ = t;
    return *this;
  }
  /// An approach along -z added to the position: the speed ramps up to v over tau_a (a cosine
  /// ramp, C^1), holds, and ramps down over tau_d once the approach has covered `cruise_to`; it
  /// covers cruise_to + v tau_d / 2 in all.
  ArenaReference& approach(double v, double cruise_to, double tau_a, double tau_d) {
    v_ = v;
    tau_a_ = tau_a;
    tau_d_ = tau_d;
    t1_ = cruise_to / v + tau_a / 2;
    return *this;
  }
  /// The approach's whole travel [m].
  double approach_travel() const {
    return v_ > 0 ? v_ * t1_ - v_ * tau_a_ / 2 + v_ * tau_d_ / 2 : 0;
  }

  PoseReference<double> at(double t) const {
    PoseReference<double> r;
    static_cast<TaskReference<double, 3>&>(r) = position_.at(t);
    r.q_d = q0_;
    if (t >= t_step_) {
      r.x += dx_;
      r.q_d = q1_;
    }
    if (v_ > 0) {
      double p = 0, v = 0, a = 0;
      const double w_a = M_PI / tau_a_, w_d = M_PI / tau_d_;
      if (t < tau_a_) {
        p = v_ * (t / 2 - std::sin(w_a * t) / (2 * w_a));
        v = v_ * (1 - std::cos(w_a * t)) / 2;
        a = v_ * w_a * std::sin(w_a * t) / 2;
      } else if (t < t1_) {
        p = v_ * tau_a_ / 2 + v_ * (t - tau_a_);
        v = v_;
      } else {
        const double u = std::min(t - t1_, tau_d_);
        p = v_ * (t1_ - tau_a_ / 2) + v_ * (u / 2 + std::sin(w_d * u) / (2 * w_d));
        v = t - t1_ < tau_d_ ? v_ * (1 + std::cos(w_d * u)) / 2 : 0;
        a = t - t1_ < tau_d_ ? -v_ * w_d * std::sin(w_d * u) / 2 : 0;
      }
      r.x.z() -= p;
      r.xd.z() -= v;
      r.xdd.z() -= a;
    }
    return r;
  }

 private:
  double v_ = 0, tau_a_ = 1, tau_d_ = 1, t1_ = 0;
  SpaceReference<double> position_;
  Eigen::Quaterniond q0_, q1_;
  Eigen::Vector3d dx_ = Eigen::Vector3d::Zero();
  double t_step_ = std::numeric_limits<double>::infinity();
};

/// The joint impedance's reference: the robot's inverse kinematics of the pose reference, solved
/// ahead on a 1 ms grid from q0 (each solution seeded by the last: the redundant arm's nearest).
class ArenaJointReference {
 public:
  ArenaJointReference(const PandaChain& model, const ArenaReference& pose,
                      const Vector<double, 7>& q0, double duration) {
    const int n = static_cast<int>(std::ceil(duration / kDt)) + 2;
    q_.reserve(static_cast<std::size_t>(n));
    Vector<double, 7> q = q0;
    for (int k = 0; k < n; ++k) {
      const auto r = pose.at(k * kDt);
      const auto sol = pose_inverse_kinematics(model, r.x, r.q_d, q, 1e-9, 400);
      if (!sol) {
        throw std::runtime_error(
            "ictl::scenarios::ArenaJointReference: no inverse kinematics at t = " +
            std::to_string(k * kDt) + " s");
      }
      q = *sol;
      q_.push_back(q);
    }
  }
  baselines::JointReference<double, 7> at(double t) const {
    const auto k = static_cast<std::size_t>(
        std::clamp(std::floor(t / kDt + 1e-9), 0.0, static_cast<double>(q_.size() - 2)));
    baselines::JointReference<double, 7> r;
    r.q_d = q_[k];
    r.qd_d = (q_[k + 1] - q_[k]) / kDt;
    return r;
  }

 private:
  static constexpr double kDt = 1e-3;
  std::vector<Vector<double, 7>> q_;
};

/// Everything a scene's run needs apart from the controller: the robot's model, the plant, the
/// table, the reference, the tick schedule and what the figures read.
struct ArenaSetup {
  ArenaScene scene;
  ArenaNominal nominal;
  PandaChain model;  ///< the robot's model: the arm with its tool (what every controller knows)
  PandaChain plant;  ///< the same with the scene's payload
  Vector<double, 7> q0 = panda_ready();
  PlaneSurface<double, 3> table;
  ArenaReference reference;
  std::vector<int> schedule;  ///< each tick's length in 0.1 ms plant steps
  ArenaTargets targets;
  double assumed_surface = 0;  ///< the table's height the scene's reference assumes [m]

  /// The payload's point in the last joint's frame (the tool's payload, 3 cm short of the tip).
  static Eigen::Vector3d payload_point(const ChainDescription& d) {
    return d.tool - d.tool_rotation * Eigen::Vector3d(0, 0, 0.03);
  }

  static ArenaSetup make(const ArenaScene& scene, const PandaModels& models,
                         const ArenaNominal& nominal = ArenaNominal()) {
    ChainDescription known = models.with_tool;
    for (ChainJoint& j : known.joints) {
      if (j.kind != JointKind::fixed) {
        j.armature = nominal.armature;
      }
    }
    ChainDescription with_payload = known;
    if (scene.payload > 0) {
      ChainBody p;  // a point mass
      p.name = "arena_payload";
      p.mass = scene.payload;
      with_payload =
          ictl::with_payload(known, p, Eigen::Matrix3d::Identity(), payload_point(known));
    }
    const PandaChain model = detail::panda_chain(known);
    const PandaChain plant =
        detail::panda_chain(with_payload).with_friction(chains::panda_friction());
    const Vector<double, 7> q0 = panda_ready();
    const auto ws0 = model.workspace(q0);
    const Eigen::Vector3d x0 = model.position(ws0);
    const Eigen::Quaterniond R0(model.orientation(ws0));
    const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ(), ey = Eigen::Vector3d::UnitY();
    const double n = nominal.depth;
    double surface = x0.z() - 10.0;  // free scenes: a table out of reach
    double true_surface = surface;
    std::optional<SpaceReference<double>> path;
    ArenaTargets targets;
    switch (scene.kind) {
      case ArenaSceneKind::tracking:
        path = SpaceReference<double>::circle(x0 - nominal.radius * Eigen::Vector3d::UnitX(), ez,
                                              x0, 2 * M_PI / nominal.turn, 1.0);
        break;
      case ArenaSceneKind::press:
      case ArenaSceneKind::slide: {
        surface = x0.z() - nominal.drop;
        true_surface = surface + scene.table_offset;
        const Eigen::Vector3d press(x0.x(), x0.y(), surface - n);
        if (scene.kind == ArenaSceneKind::press) {
          path = SpaceReference<double>::move(x0, press, 1.5);
        } else {
          path = SpaceReference<double>::waypoints(
              x0, {press, press, press + nominal.slide * ey, press + nominal.slide * ey, press},
              {1.5, 1.0, 2.0, 0.5, 2.0});
        }
        targets.force = nominal.K_x * nominal.k_e / (nominal.K_x + nominal.k_e) * n;
        break;
      }
      case ArenaSceneKind::impact:
        surface = x0.z() - 2 * nominal.drop;
        true_surface = surface;
        path = SpaceReference<double>::hold(x0);
        break;
      case ArenaSceneKind::step:
        path = SpaceReference<double>::hold(x0);
        targets.step_time = nominal.step_time;
        targets.step_size = nominal.step;
        break;
    }
    ArenaReference ref(*path, R0);
    if (scene.kind == ArenaSceneKind::impact) {
      // 0.2 s up to speed, at speed through the surface, down over 40 ms from `depth` below it.
      ref.approach(scene.impact_speed, x0.z() - surface + n, 0.2, 0.04);
      const double final_depth = ref.approach_travel() - (x0.z() - surface);
      targets.force = nominal.K_x * nominal.k_e / (nominal.K_x + nominal.k_e) * final_depth;
    }
    if (scene.kind == ArenaSceneKind::step) {
      ref.stepped(nominal.step * ey,
                  Eigen::Quaterniond(Eigen::AngleAxisd(nominal.step_rotation, ez)) * R0,
                  nominal.step_time);
    }
    ContactFriction<double> friction;
    friction.mu = 0.3;
    friction.viscous = 5;
    friction.slip_speed = 0.005;
    ArenaSetup s{scene,
                 nominal,
                 model,
                 plant,
                 q0,
                 PlaneSurface<double, 3>(Eigen::Vector3d(x0.x(), x0.y(), true_surface), ez,
                                         nominal.k_e, friction),
                 ref,
                 tick_schedule(scene),
                 targets,
                 surface};
    return s;
  }

  /// 1 ms ticks; with jitter, 0.8-1.2 ms drawn from a fixed seed, and one missed tick (2 ms, the
  /// command held) at 1 s.
  static std::vector<int> tick_schedule(const ArenaScene& scene) {
    std::vector<int> v;
    std::mt19937 gen(7);
    std::uniform_int_distribution<int> jitter(8, 12);
    int steps = 0;
    const int total = static_cast<int>(std::lround(scene.duration / 1e-4));
    bool missed = false;
    while (steps < total) {
      int n = scene.jitter ? jitter(gen) : 10;
      if (scene.jitter && !missed && steps >= 10000) {
        n = 20;
        missed = true;
      }
      n = std::min(n, total - steps);
      v.push_back(n);
      steps += n;
    }
    return v;
  }
};

/// The library's plant in the arena's loop: the chain with its friction and the table, RK4 at
/// 0.1 ms with the torque held over a tick.
class ArenaBuiltinPlant {
 public:
  using Vec7 = Vector<double, 7>;
  ArenaBuiltinPlant(const PandaChain& plant, const PlaneSurface<double, 3>& table, const Vec7& q0)
      : plant_(plant), table_(table), q_(q0) {}
  PoseMeasurement<double, 7> truth() const {
    PoseMeasurement<double, 7> m;
    m.q = q_;
    m.qd = qd_;
    const auto ws = plant_.workspace(q_);
    m.x = plant_.position(ws);
    m.fe = table_.force(m.x, plant_.jacobian(ws) * qd_);
    return m;
  }
  void advance(const Vec7& tau, int steps) {
    using Y = Vector<double, 14>;
    auto f = [&](double, const Y& y) -> Y {
      const Vec7 q = y.head<7>(), qd = y.tail<7>();
      const auto ws = plant_.workspace(q);
      const Eigen::Vector3d x = plant_.position(ws);
      const Eigen::Vector3d fe = table_.force(x, plant_.jacobian(ws) * qd);
      Y d;
      d << qd, forward_dynamics(plant_, ws, qd, tau, fe);
      return d;
    };
    Y y;
    y << q_, qd_;
    for (int j = 0; j < steps; ++j) {
      y = rk4_step(f, 0.0, y, 1e-4);
    }
    q_ = y.head<7>();
    qd_ = y.tail<7>();
  }

 private:
  PandaChain plant_;
  PlaneSurface<double, 3> table_;
  Vec7 q_, qd_ = Vec7::Zero();
};

/// The arena's loop: at each tick of the schedule the controller reads the plant through the
/// sensor model and ictl::step gives the command for the time since the last tick; the command,
/// clipped to T in the plant, is held over the tick. observe(t, dt, truth, reference, output,
/// tau) is called at every tick; a state that stops being finite or leaves 100 rad/s ends the run
/// (returns false).
template <class Plant, class Controller, class Reference, class Observe>
bool arena_loop(Plant& plant, const Controller& controller, const Reference& reference,
                const std::vector<int>& schedule, const SensorLevels& levels, Observe&& observe) {
  const Vector<double, 7> T = chains::panda_torque_limits();
  const auto sensor = sensor_model<7, 3>(levels);
  auto sensor_state = sensor.initial_state();
  auto truth = plant.truth();
  typename Controller::State state = controller.initial_state(truth);
  double t = 0, since_last = 1e-3;
  for (const int n : schedule) {
    const auto measured = ictl::detail::read(sensor, truth, sensor_state);
    const auto r = reference.at(t);
    const auto out = step(controller, measured, r, state, since_last);
    const Vector<double, 7> tau = out.u.cwiseMax(-T).cwiseMin(T);
    const double dt = n * 1e-4;
    observe(t, dt, truth, r, out, tau);
    plant.advance(tau, n);
    t += dt;
    since_last = dt;
    truth = plant.truth();
    if (!truth.q.allFinite() || !truth.qd.allFinite() || truth.qd.cwiseAbs().maxCoeff() > 100) {
      return false;
    }
  }
  return true;
}

/// The comparison's figures of one tick (the true pose against the reference).
inline ArenaTick arena_tick(const PandaChain& model, double t, double dt,
                            const PoseMeasurement<double, 7>& truth, const PoseReference<double>& r,
                            const Vector<double, 7>& u_demand, const Vector<double, 7>& u_sent,
                            bool limited, std::uint8_t events) {
  ArenaTick k;
  k.t = t;
  k.dt = dt;
  k.u_demand = u_demand;
  k.u_sent = u_sent;
  k.qd = truth.qd;
  k.limited = limited;
  k.events = events;
  const auto ws = model.workspace(truth.q);
  const Eigen::Matrix3d R = model.orientation(ws);
  k.position_error = (truth.x - r.x).norm();
  k.angle_error = orientation_error(r.q_d, Eigen::Quaterniond(R)).norm();
  const Eigen::Vector3d a = R.col(2), a_d = r.q_d.normalized().toRotationMatrix().col(2);
  k.tilt = std::atan2(a.cross(a_d).norm(), a.dot(a_d));
  k.force = std::max(0.0, -truth.fe.z());
  k.normal_speed = -(model.jacobian(ws) * truth.qd).z();
  return k;
}

/// One time-trace row of a run, for the figures (arena_<scene>.csv).
struct ArenaTraceRow {
  double t, position_error, angle_error, force, u_over_T, rate;
};

/// The robot interface every controller runs behind: a Franka's (libfranka 0.15's defaults for
/// the filter, limitRate on as franka_hw and franka_ros2 set it, the Panda's 87 / 12 N m).
inline RobotInterfaceSettings<double, 7> franka_interface(double cutoff_frequency = 100) {
  RobotInterfaceSettings<double, 7> s;
  s.cutoff_frequency = cutoff_frequency;
  s.limit_rate = true;
  s.torque_limits = chains::panda_torque_limits();
  return s;
}

/// The matched gains of a Cartesian baseline: the laws' nominal [K_x x 3; K_r x 3] and
/// [D_x x 3; D_r x 3].
inline std::pair<Vector<double, 6>, Vector<double, 6>> arena_matched(const ArenaNominal& n) {
  Vector<double, 6> K, D;
  K << n.K_x, n.K_x, n.K_x, n.K_r, n.K_r, n.K_r;
  D << n.D_x, n.D_x, n.D_x, n.D_r, n.D_r, n.D_r;
  return {K, D};
}

/// The library's stiffness law in the comparison: the Panda pose scenario's gains and design
/// (scenarios/panda.hpp) on the robot's model, in the given form.
inline PandaStiffnessSetup::PoseLaw arena_stiffness_law(const PandaChain& model,
                                                        const ArenaNominal& n, StiffnessForm form) {
  PandaStiffnessScenario sc = panda_stiffness_press_pose();
  sc.form = form;
  sc.K_P = Eigen::Vector3d::Constant(n.K_x);
  sc.K_D = Eigen::Vector3d::Constant(n.D_x);
  sc.K_R = n.K_r;
  sc.K_W = n.D_r;
  return PandaStiffnessSetup::pose_law_of(sc, model).first;
}

/// The library's adaptive law in the comparison: the Panda impedance scenario's adaptation on the
/// robot's model (the tool known, the payload not), its target impedance the nominal stiffness
/// with the scenario's inertia m_d = 2 kg and the least damping (12) allows with them,
/// b_d = max(D_x, 2 sqrt(k_d m_d)) (89 N s/m for the nominal 1000 N/m: critical damping; with
/// m_d = D_x^2 / (4 k_d) = 0.9 kg instead, the loop in contact with the 10^4 N/m table at 1 kHz
/// diverges).
inline PandaImpedanceSetup::PoseLaw arena_adaptive_law(const PandaChain& model,
                                                       const ArenaNominal& n) {
  PandaImpedanceScenario sc = panda_impedance_tool_pose();
  sc.tool_guess = 0;
  sc.K_d = n.K_x;
  sc.B_d = std::max(n.D_x, 2 * std::sqrt(n.K_x * sc.M_d));
  sc.K_dR = n.K_r;
  sc.B_dR = std::max(n.D_r, 2 * std::sqrt(n.K_r * sc.M_dR));
  return PandaImpedanceSetup::pose_law_of(sc, model);
}

/// Calls f(controller, reference) with the scene's controller behind the robot interface and the
/// reference it tracks.
template <class F>
void with_arena_controller(const ArenaSetup& s, ArenaController c, ArenaTuning tuning, F&& f) {
  using namespace baselines;  // NOLINT(google-build-using-namespace)
  const Vector<double, 7> T = chains::panda_torque_limits();
  const auto robot = franka_interface(s.nominal.cutoff_frequency);
  // The gain scale: every stiffness times g, every damping times sqrt(g) (the damping ratio kept).
  const double gk = s.nominal.gain_scale, gd = std::sqrt(gk);
  ArenaNominal n = s.nominal;
  n.K_x *= gk;
  n.K_r *= gk;
  n.D_x *= gd;
  n.D_r *= gd;
  const auto [K, D] = arena_matched(n);
  const bool matched = tuning == ArenaTuning::matched;
  auto behind_robot = [&](const auto& law, const auto& reference) {
    using L = std::decay_t<decltype(law)>;
    f(RobotTorqueInterface<L, PandaChain>(law, s.model, robot), reference);
  };
  // A library law as its users run it on a Franka: its command less the robot's gravity, under
  // the library's rate limit of 1000 N m/s (docs/theory.md, "Behind a robot that adds gravity").
  auto rate_limited = [&](const auto& law) {
    using G = GravityByRobot<std::decay_t<decltype(law)>, PandaChain>;
    return RateLimited<G>(G(law, s.model), chains::panda_torque_rate_limits(), 1e-3);
  };
  switch (c) {
    case ArenaController::ss_spsd:
    case ArenaController::ss_spd: {
      const auto law = arena_stiffness_law(
          s.model, n, c == ArenaController::ss_spd ? StiffnessForm::spd : StiffnessForm::sp_sd);
      behind_robot(rate_limited(law), s.reference);
      return;
    }
    case ArenaController::ai:
      behind_robot(rate_limited(arena_adaptive_law(s.model, n)), s.reference);
      return;
    case ArenaController::franka_ci: {
      using B = FrankaCartesianImpedance<PandaChain>;
      typename B::Gains g = B::franka_ros(s.q0, T);
      g.K *= gk;
      g.D *= gd;
      if (matched) {
        // Franka's e_o is sin(theta / 2) n: twice the rotational gains for the same small-angle
        // stiffness and damping.
        g.K = K;
        g.K.tail<3>() *= 2;
        g.D = D;
        g.D.tail<3>() *= 2;
      }
      behind_robot(B(s.model, g), s.reference);
      return;
    }
    case ArenaController::osc: {
      using B = OperationalSpaceControl<PandaChain>;
      typename B::Gains g = B::robosuite(s.q0, T);
      g.kp *= gk;
      g.kd *= gd;
      if (matched) {
        // robosuite's gains act through Lambda: divided by the mean eigenvalue of Lambda_p and
        // Lambda_o at q0, the same stiffness and damping there on average.
        const auto ws = s.model.workspace(s.q0);
        const Matrix<double, 6, 7> J = pose_jacobian(s.model, ws);
        const Matrix<double, 6, 6> Linv =
            J * linalg::inverse_symmetric(s.model.inertia(ws)) * J.transpose();
        const double lp =
            linalg::inverse_symmetric(Matrix<double, 3, 3>(Linv.topLeftCorner<3, 3>())).trace() / 3;
        const double lo =
            linalg::inverse_symmetric(Matrix<double, 3, 3>(Linv.bottomRightCorner<3, 3>()))
                .trace() /
            3;
        g.kp << K.head<3>() / lp, K.tail<3>() / lo;
        g.kd << D.head<3>() / lp, D.tail<3>() / lo;
      }
      behind_robot(B(s.model, g), s.reference);
      return;
    }
    case ArenaController::joint_impedance: {
      using B = JointImpedance<PandaChain>;
      typename B::Gains g = B::libfranka();
      g.K *= gk;
      g.D *= gd;
      if (matched) {
        // The diagonal of J^T K J at q0: each joint's stiffness against the nominal Cartesian one.
        const auto ws = s.model.workspace(s.q0);
        const Matrix<double, 6, 7> J = pose_jacobian(s.model, ws);
        g.K = (J.transpose() * K.asDiagonal() * J).diagonal();
        g.D = (J.transpose() * D.asDiagonal() * J).diagonal();
      }
      const ArenaJointReference joints(s.model, s.reference, s.q0, s.scene.duration);
      behind_robot(B(s.model, g), joints);
      return;
    }
    case ArenaController::clip_layer: {
      using B = ClipLayer<PandaChain>;
      typename B::Gains g = B::crisp(s.q0, T);
      g.K *= gk;
      g.D *= gd;
      if (matched) {
        g.K = K;
        g.D = D;
      }
      behind_robot(B(s.model, g), s.reference);
      return;
    }
  }
}

/// A run's figures and, when asked, its time trace.
struct ArenaResult {
  ArenaFigures figures;
  std::vector<ArenaTraceRow> trace;
};

/// Runs controller c with `tuning` on the scene of `s` on `plant` (the library's plant; MuJoCo's
/// is mujoco/arena.hpp's), from rest at q0.
template <class Plant>
ArenaResult run_arena(const ArenaSetup& s, ArenaController c, ArenaTuning tuning, Plant& plant,
                      bool trace = false) {
  ArenaMetrics metrics(chains::panda_torque_limits(), s.targets);
  ArenaResult result;
  with_arena_controller(s, c, tuning, [&](const auto& controller, const auto& reference) {
    Vector<double, 7> last_sent = Vector<double, 7>::Zero();
    const bool ok = arena_loop(
        plant, controller, reference, s.schedule, s.nominal.sensor,
        [&](double t, double dt, const auto& truth, const auto& r, const auto& out,
            const Vector<double, 7>& tau) {
          const PoseReference<double> pose = s.reference.at(t);
          const bool limited =
              out.controller_limited || out.robot_limited || !(tau.array() == out.u.array()).all();
          const ArenaTick k = arena_tick(s.model, t, dt, truth, pose, out.u_demand, out.u_sent,
                                         limited, out.events);
          metrics.add(k);
          if (trace) {
            const double rate = (out.u_sent - last_sent).cwiseAbs().maxCoeff() / 1e-3;
            result.trace.push_back(
                {t, k.position_error, k.angle_error, k.force,
                 out.u_demand.cwiseAbs().cwiseQuotient(chains::panda_torque_limits()).maxCoeff(),
                 rate});
          }
          last_sent = out.u_sent;
          (void)r;
        });
    if (!ok) {
      metrics.diverged();
    }
  });
  result.figures = metrics.figures();
  return result;
}

/// The same on the library's plant.
inline ArenaResult run_arena(const ArenaSetup& s, ArenaController c, ArenaTuning tuning,
                             bool trace = false) {
  ArenaBuiltinPlant plant(s.plant, s.table, s.q0);
  return run_arena(s, c, tuning, plant, trace);
}

}  // namespace ictl::scenarios
