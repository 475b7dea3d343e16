// Scenarios on the Franka Emika Panda (beyond the papers; docs/reproduction.md): both laws on a
// 7-DOF arm holding a tool with a payload, with the Panda's torque limits (87/12 N m) clipped in
// the plant, its identified friction (Gaz et al. 2019) and its 1000 N m/s torque-rate limit.
//
// The arm comes in as data (a ChainDescription, e.g. from models/urdf/panda.urdf through
// ictl::urdf), so these headers stay free of any parser: the plant is the arm with its tool
// (panda_tool.urdf, the tool point at the tool's tip); the stiffness law knows that model (its
// gravity compensation is exact, as [SS] assumes); the adaptive law knows only the bare arm and a
// guess of the tool length, and adapts the tool length and all 70 inertial parameters.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/pose_stiffness.hpp"
#include "ictl/controllers/potentials.hpp"
#include "ictl/controllers/rate_limit.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/controllers/stiffness_design.hpp"
#include "ictl/environment/plane.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/panda.hpp"
#include "ictl/saturation/functions.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/sampled.hpp"
#include "ictl/sim/simulate.hpp"
#include "ictl/trajectories/waypoints.hpp"

namespace ictl::scenarios {

/// The Panda as a chain whose one kinematic parameter is the tool point's offset along the flange
/// axis (z of link 7's frame): the same type for the plant and both laws.
using PandaChain = ChainModel<double, 7, 3, 1>;

/// The arm without a tool (panda.urdf, panda_link0 to panda_link8) and with it (panda_tool.urdf,
/// panda_link0 to panda_tool_tip).
struct PandaModels {
  ChainDescription arm;
  ChainDescription with_tool;
};

namespace detail {

inline PandaChain panda_chain(const ChainDescription& d) {
  return PandaChain(d, Eigen::Matrix3d::Identity(),
                    {UncertainTranslation{"tool", Eigen::Vector3d::UnitZ()}});
}

}  // namespace detail

/// The plant: the arm with its tool and payload, and the Panda's identified friction.
inline PandaChain panda_plant(const PandaModels& m) {
  return detail::panda_chain(m.with_tool).with_friction(chains::panda_friction());
}

/// Franka's "ready" pose [rad].
inline Vector<double, 7> panda_ready() {
  Vector<double, 7> q;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

// --- [SS] on the Panda
// ----------------------------------------------------------------------------

struct PandaStiffnessScenario {
  using Vec3 = Eigen::Vector3d;
  std::string name;
  Vector<double, 7> q0 = panda_ready();

  /// A horizontal table `drop` below the tool point at q0, of stiffness k_e; x_d `depth` below
  /// its surface (so the law presses), then (slide) moved by `slide` and back.
  double drop = 0.05, depth = 0.01, k_e = 1e4;
  Vec3 slide = Vec3::Zero();
  double settle = 3.0, slide_time = 4.0, hold = 3.0;

  /// The design: the torque envelope of (22) for these weights and split (stiffness_envelope),
  /// with the null-space damping bounded by null_bound.
  Vec3 weights = Vec3(1, 1, 1);
  double split = 0.3, epsilon = 0.01;
  /// SP-SD (20) or SPD (23); for SPD the whole budget goes to M_P (no M_D).
  StiffnessForm form = StiffnessForm::sp_sd;
  Vec3 K_P = Vec3::Constant(1000), K_D = Vec3::Constant(60);
  double null_damping = 2.0, null_bound = 1.0;
  /// The law's M_P, M_D as this fraction of the envelope's (1: the envelope; below 1 a larger
  /// guaranteed margin and a weaker push against friction; above 1 fails (22) and is rejected).
  double bound_scale = 1.0;

  double duration = 0.0;
  double step = 1e-4;  ///< plant RK4 step [s]

  /// The pose version (`_pose`): the law is the pose law holding the tool's orientation at q0
  /// (perpendicular to the table), its position part designed against T - (M_R + M_W); the
  /// table has a tangential friction at the tool tip.
  bool pose = false;
  double M_R = 1.5, M_W = 0.5;  ///< bounds of the rotational stiffness and damping [N m]
  double K_R = 60, K_W = 4;     ///< k_R [N m/rad], k_W [N m s/rad]
  ContactFriction<double> friction;

  bool sliding() const { return slide.norm() > 0; }
};

/// Settle onto the table from 5 cm above and press 1 cm into it (the law's x_d).
inline PandaStiffnessScenario panda_stiffness_press() {
  PandaStiffnessScenario s;
  s.name = "panda_stiffness_press";
  s.duration = s.settle + s.hold;
  return s;
}

/// The same, then x_d slides 20 cm along y on the table and back, in contact, and is held.
inline PandaStiffnessScenario panda_stiffness_slide() {
  PandaStiffnessScenario s;
  s.name = "panda_stiffness_slide";
  s.slide = Eigen::Vector3d(0, 0.2, 0);
  s.duration = s.settle + 2 * s.slide_time + s.hold;
  return s;
}

/// The pose versions: the press and the slide with the tool held perpendicular to the table, and
/// a friction at the tip (mu = 0.3 regularised over 5 mm/s, 5 N s/m viscous) that pushes a moment
/// about the flange while sliding.
inline PandaStiffnessScenario pose_version(PandaStiffnessScenario s) {
  s.name += "_pose";
  s.pose = true;
  s.friction.mu = 0.3;
  s.friction.viscous = 5;
  s.friction.slip_speed = 0.005;
  return s;
}
inline PandaStiffnessScenario panda_stiffness_press_pose() {
  return pose_version(panda_stiffness_press());
}
inline PandaStiffnessScenario panda_stiffness_slide_pose() {
  return pose_version(panda_stiffness_slide());
}

/// Everything a run of scenario s needs, built from the models: the plant, the law (with its
/// design from the envelope), the table and the reference; for a pose scenario also the pose law
/// (designed against T - (M_R + M_W)) and the pose reference. `law` is the position law of the
/// same scene either way (the side-by-side of the tilt).
struct PandaStiffnessSetup {
  using Sat = LinearTanhSaturation<double>;
  using SatD = HardSaturation<double>;
  using Law = SaturatingStiffnessController<PandaChain, Sat, SatD>;
  using PoseLaw = SaturatingPoseStiffnessController<PandaChain, Sat, SatD>;
  using Path = PiecewiseLinearPath<double, 3>;
  using PosePath = HeldOrientation<double, Path>;

  PandaChain plant;
  StiffnessEnvelope<double, 7, 3> envelope;
  Law law;
  PlaneSurface<double, 3> table;
  Path path;
  Eigen::Vector3d x_press;
  std::optional<PoseStiffnessEnvelope<double, 7, 3>> pose_envelope;
  std::optional<PoseLaw> pose_law;
  std::optional<PosePath> pose_path;

  /// The position law's gains for scenario s (T the Panda's limits).
  static typename Law::Gains gains(const PandaStiffnessScenario& s) {
    typename Law::Gains g;
    g.K_P = s.K_P;
    g.K_D = s.K_D;
    g.T = chains::panda_torque_limits();
    g.null_damping = s.null_damping;
    g.null_bound = s.null_bound;
    g.form = s.form;
    return g;
  }
  /// The saturations of bounds M_P (L_P = 0.9 M_P, as [SS] (34)) and M_D, scaled by bound_scale;
  /// SPD has no s_D of its own (M_D = 0): its s_D is a placeholder the law does not read.
  static std::pair<std::array<Sat, 3>, std::array<SatD, 3>> saturations(
      const PandaStiffnessScenario& s, const Eigen::Vector3d& M_P, const Eigen::Vector3d& M_D) {
    const Eigen::Vector3d P = s.bound_scale * M_P;
    const Eigen::Vector3d D =
        s.form == StiffnessForm::spd ? P : Eigen::Vector3d(s.bound_scale * M_D);
    return {{Sat(0.9 * P(0), P(0)), Sat(0.9 * P(1), P(1)), Sat(0.9 * P(2), P(2))},
            {SatD(D(0)), SatD(D(1)), SatD(D(2))}};
  }
  /// The pose law of scenario s on `plant` (its model), its position part designed against
  /// T' = T - (M_R + M_W) (every Panda joint revolute), with its envelope; the comparison
  /// (scenarios/arena.hpp) builds its laws with it too.
  static std::pair<PoseLaw, PoseStiffnessEnvelope<double, 7, 3>> pose_law_of(
      const PandaStiffnessScenario& s, const PandaChain& plant) {
    const auto env1 = pose_stiffness_envelope<double, 7, 3>(
        chains::panda_torque_limits(), plant.gravity_bound(), plant.jacobian_bound(),
        plant.prismatic_joints(), s.form, s.weights, Eigen::Vector3d::Constant(s.split),
        s.M_R + s.M_W, s.M_W / (s.M_R + s.M_W), s.epsilon, s.null_bound);
    const auto [sp, sd] = saturations(s, env1.position.M_P, env1.position.M_D);
    typename PoseLaw::RotationGains r;
    r.K_R = s.K_R;
    r.K_W = s.K_W;
    return {PoseLaw(plant, gains(s), sp, sd, r, Sat(0.9 * env1.M_R, env1.M_R), SatD(env1.M_W)),
            env1};
  }

  static PandaStiffnessSetup make(const PandaStiffnessScenario& s, const PandaModels& m) {
    if (!(s.bound_scale > 0)) {
      ictl::detail::fail("ictl::scenarios::PandaStiffnessSetup: bound_scale = ", s.bound_scale,
                         " must be > 0");
    }
    const PandaChain plant = panda_plant(m);
    const auto env = stiffness_envelope<double, 7, 3>(
        chains::panda_torque_limits(), plant.gravity_bound(), plant.jacobian_bound(), s.form,
        s.weights, Eigen::Vector3d::Constant(s.split), s.epsilon, s.null_bound);
    const auto [sp, sd] = saturations(s, env.M_P, env.M_D);
    const Eigen::Vector3d x0 = plant.position(plant.workspace(s.q0));
    const Eigen::Vector3d surface = x0 - Eigen::Vector3d(0, 0, s.drop);
    const Eigen::Vector3d press = surface - Eigen::Vector3d(0, 0, s.depth);
    std::vector<Eigen::Vector3d> points = {press};
    std::vector<double> times = {s.settle};
    if (s.sliding()) {
      times = {s.settle, s.slide_time, s.slide_time};
      points = {press, press + s.slide, press};
    }
    PandaStiffnessSetup setup{
        plant,
        env,
        Law(plant, gains(s), sp, sd),
        PlaneSurface<double, 3>(surface, Eigen::Vector3d::UnitZ(), s.k_e, s.friction),
        Path(press, points, times),
        press,
        std::nullopt,
        std::nullopt,
        std::nullopt};
    if (s.pose) {
      auto [law, env1] = pose_law_of(s, plant);
      setup.pose_envelope = env1;
      setup.pose_law.emplace(std::move(law));
      setup.pose_path.emplace(setup.path,
                              Eigen::Quaterniond(plant.orientation(plant.workspace(s.q0))));
    }
    return setup;
  }
};

// --- [AI] on the Panda
// ----------------------------------------------------------------------------

/// A horizontal circle of radius r through the start point, whose centre moves by `shift` with a
/// cosine ramp from t_shift to t_shift + ramp (towards a wall, so the circle then presses on it).
struct ShiftingCircle {
  using Vec3 = Eigen::Vector3d;
  Vec3 start = Vec3::Zero();
  double radius = 0.1, omega = 1.0;
  Vec3 shift = Vec3::Zero();
  double t_shift = 0.0, ramp = 1.0;

  TaskReference<double, 3> at(double t) const {
    const double c = std::cos(omega * t), s = std::sin(omega * t);
    const Vec3 centre = start - radius * Vec3::UnitX();
    TaskReference<double, 3> r;
    r.x = centre + radius * Vec3(c, s, 0);
    r.xd = radius * omega * Vec3(-s, c, 0);
    r.xdd = -radius * omega * omega * Vec3(c, s, 0);
    const double tau = std::min(std::max((t - t_shift) / ramp, 0.0), 1.0);
    if (tau > 0) {
      const double w = M_PI / ramp;
      r.x += 0.5 * (1 - std::cos(M_PI * tau)) * shift;
      if (tau < 1) {
        r.xd += 0.5 * w * std::sin(M_PI * tau) * shift;
        r.xdd += 0.5 * w * w * std::cos(M_PI * tau) * shift;
      }
    }
    return r;
  }
};

struct PandaImpedanceScenario {
  std::string name = "panda_impedance_tool";
  Vector<double, 7> q0 = panda_ready();
  /// What the law is told of the tool: its length guessed 30 % short (the true one is the
  /// plant's); the inertial parameters are the bare arm's (the tool and payload unknown).
  double tool_guess = 0.07;
  /// The circle (radius 10 cm, 5 s a turn) in free space for three turns, then shifted 8 cm
  /// towards a wall 5 cm beyond it, so the last 3 cm of each turn press on the wall.
  double radius = 0.1, omega = 2 * M_PI / 5;
  double t_shift = 15.0, ramp = 2.0, shift = 0.08, wall_gap = 0.05, k_e = 5000;
  double duration = 30.0;
  double step = 1e-4;
  /// Gains: an impedance of M_d, B_d, K_d, the PD potential's K_P, and adaptation rates.
  double M_d = 2, B_d = 60, K_d = 150, K_D = 400, K_P = 3000;
  double Gamma_k = 0.1, Lambda_k = 250, lambda = 10, lambda_a = 1.0 / 60;
  /// Gamma_d = gamma diag(sigma^2): each inertial parameter adapts in proportion to how uncertain
  /// it is, sigma the prior of its error. Links 1-6 (identified by Gaz et al.): 10 % of the mass,
  /// mass x 1 cm for the first moments, mass x (3 cm)^2 for the inertias; link 7 with the unknown
  /// tool and payload: sigma_m = 1.5 kg, 1.5 kg x 15 cm, 1.5 kg x (15 cm)^2. The estimates are
  /// held within 3 sigma of the bare arm's values (masses >= half the link's).
  double gamma = 16, payload_mass = 1.5, payload_reach = 0.15;
  /// The null-space posture term towards q0.
  double posture_stiffness = 10, posture_damping = 3;
  /// The pose version (`_pose`): the tool's orientation at q0 held along the circle by the pose
  /// law, with its rotational impedance and gains (the same bandwidths as the position rows:
  /// k_PR / m_dR = K_P / M_d, k_DR / m_dR = K_D / M_d).
  bool pose = false;
  double M_dR = 0.05, B_dR = 1.5, K_dR = 5, K_DR = 10, K_PR = 75;
};

/// The unknown tool with the tool's orientation held along the circle and on the wall.
inline PandaImpedanceScenario panda_impedance_tool_pose() {
  PandaImpedanceScenario s;
  s.name = "panda_impedance_tool_pose";
  s.pose = true;
  return s;
}

/// Everything a run of scenario s needs; for a pose scenario also the pose law (the same gains on
/// the position rows) and the circle with the orientation held.
struct PandaImpedanceSetup {
  using Law = AdaptiveImpedanceController<PandaChain>;
  using PoseLaw = AdaptivePoseImpedanceController<PandaChain>;
  using PoseCircle = HeldOrientation<double, ShiftingCircle>;
  PandaChain plant;
  PandaChain model;  ///< what the law knows: the bare arm
  Law law;
  PlaneSurface<double, 3> wall;
  ShiftingCircle circle;
  std::optional<PoseLaw> pose_law;
  std::optional<PoseCircle> pose_circle;

  /// The position law's gains, options and initial tool estimate for scenario s on `model`.
  struct LawParts {
    typename Law::Gains gains;
    typename Law::Options options;
    PandaChain::KinParams theta_k0;
  };
  static PdPotential<double, 3> potential(const PandaImpedanceScenario& s) {
    return PdPotential<double, 3>(Eigen::Vector3d::Constant(s.K_P));
  }
  static LawParts law_parts(const PandaImpedanceScenario& s, const PandaChain& model) {
    typename Law::Gains g;
    g.M_d.setConstant(s.M_d);
    g.B_d.setConstant(s.B_d);
    g.K_d.setConstant(s.K_d);
    g.K_D.setConstant(s.K_D);
    const PandaChain::DynParams& th = model.dynamic_parameters();
    PandaChain::DynParams sigma;
    for (Eigen::Index k = 0; k < 7; ++k) {
      const double m0 = th(10 * k), r = s.payload_reach, mp = s.payload_mass;
      const bool payload = k == 6;
      const double sm = payload ? mp : 0.1 * m0;
      const double sc = payload ? mp * r : 0.01 * m0;
      const double si = payload ? mp * r * r : 0.03 * 0.03 * m0;
      sigma.segment<10>(10 * k) << sm, Eigen::Vector3d::Constant(sc),
          Vector<double, 6>::Constant(si);
    }
    g.Gamma_d = s.gamma * sigma.cwiseAbs2();
    g.Gamma_k.setConstant(s.Gamma_k);
    g.Lambda_k.setConstant(s.Lambda_k);
    g.lambda = s.lambda;
    g.lambda_a = s.lambda_a;
    typename Law::Options o;
    o.posture = s.q0;
    o.posture_stiffness.setConstant(s.posture_stiffness);
    o.posture_damping.setConstant(s.posture_damping);
    o.torque_limit = chains::panda_torque_limits();
    // Parameter projection: within 3 sigma of the bare arm, masses at least half the link's; the
    // tool offset in [0, 0.5] m.
    o.theta_d_min = th - 3 * sigma;
    o.theta_d_max = th + 3 * sigma;
    for (Eigen::Index k = 0; k < 7; ++k) {
      o.theta_d_min(10 * k) = std::max(o.theta_d_min(10 * k), 0.5 * th(10 * k));
    }
    o.theta_k_min.setConstant(model.kinematic_parameters()(0));
    o.theta_k_max.setConstant(model.kinematic_parameters()(0) + 0.5);
    const PandaChain::KinParams theta_k0 =
        model.kinematic_parameters() + PandaChain::KinParams::Constant(s.tool_guess);
    return LawParts{g, o, theta_k0};
  }

  /// The pose law of scenario s on `model` (what the law knows) with its gains, options and
  /// initial tool estimate; the comparison (scenarios/arena.hpp) builds its law with it too.
  static PoseLaw pose_law_of(const PandaImpedanceScenario& s, const PandaChain& model) {
    const LawParts p = law_parts(s, model);
    typename PoseLaw::Gains pg;
    static_cast<typename Law::Gains&>(pg) = p.gains;
    pg.rotation.M_d = s.M_dR;
    pg.rotation.B_d = s.B_dR;
    pg.rotation.K_d = s.K_dR;
    pg.rotation.K_D = s.K_DR;
    pg.rotation.K_P = s.K_PR;
    return PoseLaw(model, potential(s), pg, model.dynamic_parameters(), p.theta_k0,
                   AccelerationSource::filtered, p.options);
  }

  static PandaImpedanceSetup make(const PandaImpedanceScenario& s, const PandaModels& m) {
    const PandaChain plant = panda_plant(m);
    const PandaChain model = detail::panda_chain(m.arm);
    const LawParts p = law_parts(s, model);
    const PandaChain::DynParams& th = model.dynamic_parameters();
    const Eigen::Vector3d x0 = plant.position(plant.workspace(s.q0));
    ShiftingCircle c;
    c.start = x0;
    c.radius = s.radius;
    c.omega = s.omega;
    c.shift = Eigen::Vector3d(s.shift, 0, 0);
    c.t_shift = s.t_shift;
    c.ramp = s.ramp;
    const PlaneSurface<double, 3> wall(x0 + Eigen::Vector3d(s.wall_gap, 0, 0),
                                       -Eigen::Vector3d::UnitX(), s.k_e);
    PandaImpedanceSetup setup{
        plant,
        model,
        Law(model, potential(s), p.gains, th, p.theta_k0, AccelerationSource::filtered, p.options),
        wall,
        c,
        std::nullopt,
        std::nullopt};
    if (s.pose) {
      setup.pose_law.emplace(pose_law_of(s, model));
      setup.pose_circle.emplace(c, Eigen::Quaterniond(plant.orientation(plant.workspace(s.q0))));
    }
    return setup;
  }
};

// --- Running them
// ---------------------------------------------------------------------------------

/// The law of a 1 kHz run: under the Panda's torque-rate limit, starting from the gravity torque
/// at q0 (a robot already holding its pose).
template <class Law>
RateLimited<Law> panda_rate_limited(const Law& law, const PandaChain& plant,
                                    const Vector<double, 7>& q0) {
  return RateLimited<Law>(law, chains::panda_torque_rate_limits(), 1e-3,
                          plant.gravity(plant.workspace(q0)));
}

enum class PandaLoop {
  continuous,  ///< the law in continuous time, RK4 at 1e-4 s (no rate limit: it needs ticks)
  sampled      ///< a 1 kHz loop, zero-order hold, the plant RK4 at 1e-4 s, the rate limit on
};

/// Runs `law` on `plant` from rest at q0 for `duration`, the torque limits clipped in the plant,
/// calling observe(controller, signals) every 1 ms (the controller is the rate-limited one in a
/// sampled run; signals a ClosedLoop::Signals or an ictl::Sample, whose fields are named alike).
/// A sampled run reads the plant through `sensor` (a continuous one measures exactly).
template <class Law, class Env, class Traj, class Observe,
          class Sensor = ExactMeasurement<double, 7, 3>>
void run_panda(PandaLoop kind, const PandaChain& plant, const Law& law, const Env& env,
               const Traj& traj, const Vector<double, 7>& q0, double duration, Observe&& observe,
               const Sensor& sensor = Sensor()) {
  const Vector<double, 7> T = chains::panda_torque_limits();
  auto go = [&](const auto& controller, auto&& simulate_loop) {
    using C = std::decay_t<decltype(controller)>;
    using Loop = ClosedLoop<PandaChain, C, Env, Traj>;
    typename Loop::Options lo;
    lo.torque_limit = T;
    const Loop loop(plant, controller, env, traj, lo);
    simulate_loop(loop, loop.initial_state(q0, Vector<double, 7>::Zero()));
  };
  if (kind == PandaLoop::continuous) {
    go(law, [&](const auto& loop, const auto& X0) {
      using State = std::decay_t<decltype(X0)>;
      SimulationSettings set;
      set.step = 1e-4;
      set.duration = duration;
      simulate(loop, X0, set,
               [&](double t, const State& X) { observe(loop.controller(), loop.signals(t, X)); });
    });
  } else {
    go(panda_rate_limited(law, plant, q0), [&](const auto& loop, const auto& X0) {
      SampledSettings ss;
      ss.period = 1e-3;
      ss.substeps = 10;
      ss.duration = duration;
      simulate_sampled(loop, X0, ss, sensor,
                       [&](const auto& sample) { observe(loop.controller(), sample); });
    });
  }
}

}  // namespace ictl::scenarios
