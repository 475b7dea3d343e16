// MuJoCo as the plant of any controller of the library (optional: needs MuJoCo, e.g. Debian's
// libmujoco-dev; link mujoco::mujoco). Each control period the adapter reads the joint state from
// mjData and the end effector from a site, evaluates the library's environment model at it (so the
// contact is the same law as in the built-in simulator), runs the controller's fixed-period step,
// and applies tau - J^T f_e through qfrc_applied while MuJoCo integrates (mj_step with the model's
// integrator, RK4 in the shipped models): tau held over the period, f_e (and a plant friction
// given to set_friction) re-evaluated before every MuJoCo step.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <mujoco/mujoco.h>

#include "ictl/controllers/fixed_period.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/chain/description.hpp"
#include "ictl/models/friction.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/sample.hpp"
#include "ictl/sim/simulate.hpp"

namespace ictl::mujoco {

/// An mjModel with its mjData, loaded from an MJCF file or string.
class Model {
 public:
  /// \throws std::runtime_error with MuJoCo's message when the model does not load
  static Model from_file(const std::string& path) {
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (m == nullptr) {
      throw std::runtime_error("ictl::mujoco::Model: cannot load " + path + ": " + error);
    }
    return Model(m);
  }
  static Model from_string(const std::string& xml) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size())) != 0) {
      throw std::runtime_error("ictl::mujoco::Model: cannot stage the MJCF text");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml.data(), xml.size());
    char error[1000] = "";
    mjModel* m = mj_loadXML("model.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (m == nullptr) {
      throw std::runtime_error(std::string("ictl::mujoco::Model: ") + error);
    }
    return Model(m);
  }

  /// A URDF file as MuJoCo loads it, made the plant of `chain` (ictl::urdf::load_chain of the same
  /// file, ictl::with_armature if the arm has rotor inertias), so that one URDF serves the
  /// library's simulator, MuJoCo and the laws. What MuJoCo changes on the way, and what is done:
  /// - a link on a fixed joint (the tool frame) is merged into its parent and there is no site:
  ///   the plant's tool point is the chain's (Plant's body constructor with tool_body(),
  ///   ChainDescription::tool);
  /// - each link's inertia tensor is diagonalised into principal axes (exact to about 1e-9 of it);
  /// - URDF has no armature: the chain's is written into dof_armature by joint name;
  /// - URDF's joint damping (the dynamics element) is MuJoCo's joint damping, the chain's viscous
  ///   friction alike;
  /// - the step becomes `timestep` with MuJoCo's RK4 (its URDF default is 2 ms, Euler).
  /// \throws std::runtime_error when MuJoCo cannot load the file; std::invalid_argument when a
  ///         moving joint of the chain is not a hinge or slide joint of the model of that name
  static Model from_urdf(const std::string& path, const ChainDescription& chain, double timestep) {
    constexpr const char* where = "ictl::mujoco::Model::from_urdf";
    ictl::detail::require_positive(where, "timestep", timestep);
    Model model = from_file(path);
    mjModel* m = model.m_;
    for (const ChainJoint& j : normalize(chain).joints) {
      const int id = mj_name2id(m, mjOBJ_JOINT, j.name.c_str());
      if (id < 0 || (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE)) {
        ictl::detail::fail(where, ": ", path, " has no hinge or slide joint '", j.name,
                           "' of the chain");
      }
      m->dof_armature[m->jnt_dofadr[id]] = j.armature;
    }
    m->opt.timestep = timestep;
    m->opt.integrator = mjINT_RK4;
    mj_setConst(m, model.d_);  // the constants that depend on the armature
    mj_resetData(m, model.d_);
    return model;
  }

  /// The body that carries the chain's tool point in a model from_urdf loaded: the body of the
  /// chain's last moving joint (its offset there is ChainDescription::tool of the normalised
  /// chain).
  std::string tool_body(const ChainDescription& chain) const {
    const ChainDescription n = normalize(chain);
    const int id = mj_name2id(m_, mjOBJ_JOINT, n.joints.back().name.c_str());
    if (id < 0) {
      ictl::detail::fail("ictl::mujoco::Model::tool_body: no joint '", n.joints.back().name, "'");
    }
    return mj_id2name(m_, mjOBJ_BODY, m_->jnt_bodyid[id]);
  }

  Model(Model&& o) noexcept : m_(o.m_), d_(o.d_) {
    o.m_ = nullptr;
    o.d_ = nullptr;
  }
  Model& operator=(Model&&) = delete;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  ~Model() {
    if (d_ != nullptr) {
      mj_deleteData(d_);
    }
    if (m_ != nullptr) {
      mj_deleteModel(m_);
    }
  }

  mjModel* model() const { return m_; }
  mjData* data() const { return d_; }
  double timestep() const { return m_->opt.timestep; }

 private:
  explicit Model(mjModel* m) : m_(m), d_(mj_makeData(m)) {}
  mjModel* m_;
  mjData* d_;
};

/// Reads a robot of N joints (the first N degrees of freedom) and an end-effector site of a MuJoCo
/// model as the library's measurement, in a task frame that is a fixed selection of world axes.
template <int N, int M>
class Plant {
 public:
  using JointVector = Vector<double, N>;
  using TaskVector = Vector<double, M>;
  using Jacobian = Matrix<double, M, N>;
  using MeasurementType = Measurement<double, N, M>;

  /// \param model  the MuJoCo model (kept by reference)
  /// \param site   name of the end-effector site
  /// \param world_to_task rows select the task coordinates from world coordinates (e.g. x and z of
  ///        a planar arm in the x-z plane)
  Plant(const Model& model, const std::string& site, const Matrix<double, M, 3>& world_to_task)
      : Plant(model, site_body(model, site), site_offset(model, site), world_to_task) {}

  /// The end effector as a point fixed in a body: `offset` in the body's frame (a model loaded from
  /// URDF has no site, and MuJoCo merges a tip link on a fixed joint into its parent: the tool
  /// point is then the chain's, ChainDescription::tool, in the last moving link's body).
  /// \param model  the MuJoCo model (kept by reference)
  /// \param body   name of the body that carries the tool point
  /// \param offset the tool point in that body's frame [m]
  /// \param world_to_task rows select the task coordinates from world coordinates
  Plant(const Model& model, const std::string& body, const Vector<double, 3>& offset,
        const Matrix<double, M, 3>& world_to_task)
      : Plant(model, mj_name2id(model.model(), mjOBJ_BODY, body.c_str()), offset, world_to_task) {
    if (body_ < 0) {
      detail::fail("ictl::mujoco::Plant: no body named '", body, "' in the model");
    }
  }

  void set_state(const JointVector& q, const JointVector& qd) const {
    mjData* d = model_.data();
    for (int i = 0; i < N; ++i) {
      d->qpos[i] = q(i);
      d->qvel[i] = qd(i);
    }
    mj_forward(model_.model(), d);
  }

  JointVector q() const { return Eigen::Map<const JointVector>(model_.data()->qpos); }
  JointVector qd() const { return Eigen::Map<const JointVector>(model_.data()->qvel); }
  double time() const { return model_.data()->time; }

  /// End-effector position and task Jacobian at the current state (kinematics must be current).
  void kinematics(TaskVector& x, Jacobian& J) const {
    const mjModel* m = model_.model();
    mjData* d = model_.data();
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(
        d->xmat + std::ptrdiff_t{9} * body_);
    const Vector<double, 3> p =
        Eigen::Map<const Vector<double, 3>>(d->xpos + std::ptrdiff_t{3} * body_) + R * offset_;
    x = P_ * p;
    double jacp[3 * kMaxDof];
    mj_jac(m, d, jacp, nullptr, p.data(), body_);
    const Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>, 0,
                     Eigen::OuterStride<>>
        jw(jacp, 3, m->nv, Eigen::OuterStride<>(m->nv));
    J = P_ * jw.leftCols<N>();
  }

  /// A plant friction of the library's (e.g. chains::panda_friction(), Gaz et al.'s model) as a
  /// joint torque: its viscous and smooth parts, evaluated at the velocity before every MuJoCo
  /// step (explicit in time: stable while the step is below 2 I / (d tau_f / d qd), about 7 ms on
  /// the Panda's last joint against MuJoCo's 0.1 ms). Coulomb levels are MuJoCo's
  /// own (frictionloss in the MJCF) and rejected here.
  void set_friction(const JointFriction<double, N>& friction) {
    if (friction.has_coulomb()) {
      detail::fail(
          "ictl::mujoco::Plant::set_friction: Coulomb levels belong in the MJCF "
          "(frictionloss), not here");
    }
    friction_ = friction;
    has_friction_ = true;
  }

  /// The torque tau plus the contact torque -J^T f_e, held until the next call.
  void apply(const JointVector& tau, const Jacobian& J, const TaskVector& fe) const {
    applied_ = tau - J.transpose() * fe;
    for (int i = 0; i < N; ++i) {
      model_.data()->qfrc_applied[i] = applied_(i);
    }
  }

  void advance() const {
    if (has_friction_) {
      const JointVector v = qd();
      const JointVector f = friction_.viscous().cwiseProduct(v) + friction_.smooth_torque(v);
      for (int i = 0; i < N; ++i) {
        model_.data()->qfrc_applied[i] = applied_(i) - f(i);
      }
    }
    mj_step(model_.model(), model_.data());
  }
  /// Recomputes the kinematics (site positions, Jacobians) of the current state.
  void refresh() const { mj_forward(model_.model(), model_.data()); }
  double timestep() const { return model_.timestep(); }

  /// M(q) and the bias force C qd + g (with passive forces, e.g. joint damping, in qfrc_passive).
  void dynamics(Matrix<double, N, N>& Mq, JointVector& bias) const {
    const mjModel* m = model_.model();
    mjData* d = model_.data();
    mj_forward(m, d);
    double dense[kMaxDof * kMaxDof];
    mj_fullM(m, dense, d->qM);
    for (int i = 0; i < N; ++i) {
      bias(i) = d->qfrc_bias[i];
      for (int j = 0; j < N; ++j) {
        Mq(i, j) = dense[i * m->nv + j];
      }
    }
  }

 private:
  static constexpr int kMaxDof = 16;

  Plant(const Model& model, int body, const Vector<double, 3>& offset,
        const Matrix<double, M, 3>& world_to_task)
      : model_(model), P_(world_to_task), body_(body), offset_(offset) {
    if (model.model()->nv < N || model.model()->nq < N) {
      detail::fail("ictl::mujoco::Plant: the model has ", model.model()->nv,
                   " degrees of freedom, fewer than ", N);
    }
    if (model.model()->nv > kMaxDof) {
      detail::fail("ictl::mujoco::Plant: at most ", kMaxDof, " degrees of freedom");
    }
    if (!offset.allFinite()) {
      detail::fail("ictl::mujoco::Plant: the tool offset must be finite");
    }
  }
  static int site_id(const Model& model, const std::string& site) {
    const int s = mj_name2id(model.model(), mjOBJ_SITE, site.c_str());
    if (s < 0) {
      detail::fail("ictl::mujoco::Plant: no site named '", site, "' in the model");
    }
    return s;
  }
  // A site is a point of its body: its position in the body's frame.
  static int site_body(const Model& model, const std::string& site) {
    return model.model()->site_bodyid[site_id(model, site)];
  }
  static Vector<double, 3> site_offset(const Model& model, const std::string& site) {
    return Eigen::Map<const Vector<double, 3>>(model.model()->site_pos +
                                               std::ptrdiff_t{3} * site_id(model, site));
  }

  const Model& model_;
  Matrix<double, M, 3> P_;
  int body_ = -1;
  Vector<double, 3> offset_ = Vector<double, 3>::Zero();
  JointFriction<double, N> friction_;
  bool has_friction_ = false;
  mutable JointVector applied_ = JointVector::Zero();
};

struct RunSettings {
  double duration = 10.0;  ///< simulated time [s]
  int steps_per_tick = 1;  ///< MuJoCo steps per control period (period = steps_per_tick * timestep)
  double log_period = 1e-3;  ///< observer period (a whole number of control periods)
};

/// Runs `controller` on the MuJoCo plant for s.duration from the plant's current state, with the
/// actuator limits `torque_limit` applied to the command and the contact of `environment`; the
/// controller reads the plant through `sensor` (a measurement model,
/// ictl/sim/measurement_model.hpp). observer(sample) is called at t = 0 and every log_period,
/// before the tick's step, with an ictl::Sample (true and measured readings, reference, output,
/// controller state, applied torque). Throws SimulationDiverged when the state stops being finite.
template <int N, int M, class Controller, class Environment, class Trajectory, class Sensor,
          class Observer>
void run(const Plant<N, M>& plant, const Controller& controller, const Environment& environment,
         const Trajectory& trajectory, const Vector<double, N>& torque_limit, const RunSettings& s,
         const Sensor& sensor, Observer&& observer) {
  const double period = s.steps_per_tick * plant.timestep();
  SimulationSettings grid_settings;
  grid_settings.step = period;
  grid_settings.duration = s.duration;
  grid_settings.log_period = s.log_period;
  const detail::StepGrid grid = detail::make_grid(grid_settings);

  typename Controller::MeasurementType m;
  Vector<double, M> x;
  Matrix<double, M, N> J;
  auto measure = [&] {
    m.q = plant.q();
    m.qd = plant.qd();
    plant.kinematics(x, J);
    m.x = x;
    m.fe = environment.force(x, J * m.qd);
  };
  measure();
  auto sensor_state = sensor.initial_state();
  typename Controller::State state = controller.initial_state(m);
  Sample<Controller> sample;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * period;
    if (!m.q.allFinite() || !m.qd.allFinite()) {
      throw SimulationDiverged(t, 0);
    }
    const typename Controller::MeasurementType measured = detail::read(sensor, m, sensor_state);
    const typename Controller::Reference ref = trajectory.at(t);
    const typename Controller::State before = state;
    const auto out = step(controller, measured, ref, state, period);
    const Vector<double, N> tau = out.u.cwiseMax(-torque_limit).cwiseMin(torque_limit);
    if (k % grid.log_every == 0 || k == grid.steps) {
      sample.t = t;
      sample.measurement = m;
      sample.measured = measured;
      sample.reference = ref;
      sample.output = out;
      sample.controller_state = before;
      sample.tau = tau;
      observer(static_cast<const Sample<Controller>&>(sample));
    }
    if (k == grid.steps) {
      break;
    }
    // The true contact force acts on the plant, evaluated at every MuJoCo step (a stiff surface
    // sampled only at the control period would ring differently from the built-in plant's).
    Vector<double, M> fe = m.fe;
    for (int j = 0; j < s.steps_per_tick; ++j) {
      plant.apply(tau, J, fe);
      plant.advance();
      plant.refresh();  // kinematics of the new state
      if (j + 1 < s.steps_per_tick) {
        plant.kinematics(x, J);
        fe = environment.force(x, J * plant.qd());
      }
    }
    measure();
  }
}

/// The same with exact measurements.
template <int N, int M, class Controller, class Environment, class Trajectory, class Observer>
void run(const Plant<N, M>& plant, const Controller& controller, const Environment& environment,
         const Trajectory& trajectory, const Vector<double, N>& torque_limit, const RunSettings& s,
         Observer&& observer) {
  const ExactMeasurement<double, N, M> exact;
  run(plant, controller, environment, trajectory, torque_limit, s, exact,
      std::forward<Observer>(observer));
}

}  // namespace ictl::mujoco
