// Adaptive impedance control with kinematic and dynamic parametric uncertainty, [AI] (16)-(19),
// (25):
//
//   tau = M0^(q) J^^-1(q) [a - d/dt(J^) qd] + C^(q, qd) qd + g^(q) + J^T^(q) f_e + delta_M,
//   a   = xdd_d - xdd_fe + M_d^-1 [grad U_P(xi~) + K_D zeta^],        delta_M = [M^(q) - M0^(q)]
//   qdd, d/dt theta_d^ = Gamma_d Phi_d^T M_d (xi~ + zeta^),                                    (17)
//   d/dt theta_k^ = Gamma_k [Phi_e^T M_d (xi~ + zeta^) - W_k^T Lambda_k (W_k theta_k^ + w_0 - z)],
//                                                                                             (18)
// with xi~ = x_d - x - x_fe (10), x_fe = [s^2 M_d + s B_d + K_d]^-1 f_e (11), zeta^ = xd_d - J^ qd
// - xd_fe, z = [lambda/(lambda + s)] xd and W_k = [lambda/(lambda + s)] Y_k (5), Phi_d = J^ M0^-1
// Y_d, Phi_e = J^ M0^-1 Y_e. Hats are the model evaluated at the current estimates; M0^ at
// theta_d^(0). w_0 = [lambda/(lambda + s)] v_0 filters the part v_0 of J qd that no uncertain
// parameter enters (J qd = Y_k theta_k + v_0, as for a chain with some translations known; zero
// for the papers' models, where (18) is the paper's): then z = W_k theta_k + w_0 and the prediction
// error W_k theta_k^ + w_0 - z = W_k (theta_k^ - theta_k), as in the paper.
//
// qdd is the filtered estimate alpha = [s/(lambda_a s + 1)] qd of [AI] Section 5 by default, or the
// measured acceleration (the idealised loop of the stability proof).
//
// A redundant arm (n > m, beyond the paper): J^^-1 is the dynamically consistent inverse
// J^# = M0^-1 J^T (J M0^-1 J^T)^-1 and an optional posture torque enters through
// N^T = I - J^T J^#T (Options), which keeps the task-space closed loop (28a) of the proof:
// J J^# = I and J M0^-1 N^T = 0 (docs/theory.md says what the proof then covers).
//
// The pose (PoseTask, beyond the paper): m = 6 rows, the position rows above and three rotational
// rows in the base frame with isotropic gains,
//
//   xi_R = e(R_d, R(q)) - phi_fe,   zeta_R = w_d - J_w(q) qd - d/dt phi_fe,
//   m_dR phi_fe'' + b_dR phi_fe' + k_dR phi_fe = m_e                    (11) on the contact moment,
//   a_R  = wd_d - phi_fe'' + m_dR^-1 [k_PR xi_R + k_DR zeta_R]          (19) with U_R =
//   k_PR|xi_R|^2/2,
//
// e the orientation error of core/rotation.hpp (R_d = exp([e]x) R), J = [J^; J_w] in (16) and in
// Phi_d, Phi_e (17)-(18), J^T [f_e; m_e] for the contact term and M_d (xi~ + zeta^) with the
// rotational rows m_dR (xi_R + zeta_R) as the weight of (17)-(18). J_w and the moment's term do not
// depend on theta_k; the kinematic prediction (18) stays on the position rows. V of (31) gains the
// rotational rows of eps^T X eps and U_R; docs/theory.md, "The adaptive law on the pose", derives
// dV/dt and says what it covers (set-point orientations, contacts without a moment).
//
// d/dt(J^) qd is the total time derivative of the estimated task velocity J(q, theta_k^) qd at
// fixed qd: (dJ/dq qd) qd at theta_k^ plus Y_k(q, qd) d/dt theta_k^ (J is linear in theta_k). Both
// terms are needed for the closed loop (28a) of the proof, and the second is available without qdd
// because (18) does not depend on it.
#pragma once

#include <algorithm>
#include <cmath>

#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "ictl/controllers/potentials.hpp"
#include "ictl/controllers/sampled_loop.hpp"
#include "ictl/core/linalg.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/concept.hpp"

namespace ictl {

/// Controller state of the adaptive impedance law: estimates and every filter state, packed in one
/// fixed-size vector so the simulator's integrator advances it together with the plant.
/// MF is the number of rows of the impedance filter (11): m, or m + 3 on the pose (the rotational
/// impedance's too).
template <typename Scalar, int N, int M, int R, int P, int MF = M>
class AdaptiveImpedanceState : public Vector<Scalar, P + R + 2 * MF + 2 * M + M * R + N> {
 public:
  static constexpr int kThetaD = 0;            ///< theta_d^ (p)
  static constexpr int kThetaK = kThetaD + P;  ///< theta_k^ (r)
  static constexpr int kXfe = kThetaK + R;     ///< x_fe, output of F(s) (MF)
  static constexpr int kXdFe = kXfe + MF;      ///< d/dt x_fe (MF)
  static constexpr int kW = kXdFe + MF;    ///< w = [lambda/(lambda + s)] x, so z = lambda (x - w)
  static constexpr int kWk = kW + M;       ///< W_k, column-major (m x r)
  static constexpr int kW0 = kWk + M * R;  ///< [lambda/(lambda + s)] v_0, the known velocity
  static constexpr int kVa =
      kW0 + M;  ///< v = [1/(lambda_a s + 1)] qd, so alpha = (qd - v)/lambda_a
  static constexpr int kSize = kVa + N;

  using Base = Vector<Scalar, kSize>;
  using WkMatrix = Matrix<Scalar, M, R>;

  /// Name of component i in the paper's notation (1-based indices), for error messages.
  static std::string name(int i) {
    auto one = [](const char* what, int k) { return what + std::to_string(k + 1); };
    if (i < kThetaK) {
      return one("theta_d^", i - kThetaD);
    }
    if (i < kXfe) {
      return one("theta_k^", i - kThetaK);
    }
    if (i < kXdFe) {
      return one("x_fe", i - kXfe);
    }
    if (i < kW) {
      return one("dx_fe", i - kXdFe);
    }
    if (i < kWk) {
      return one("w", i - kW);
    }
    if (i < kW0) {
      const int k = i - kWk;  // column-major
      return "W_k(" + std::to_string(k % M + 1) + "," + std::to_string(k / M + 1) + ")";
    }
    if (i < kVa) {
      return one("w_0", i - kW0);
    }
    return one("v_a", i - kVa);
  }

  AdaptiveImpedanceState() : Base(Base::Zero()) {}
  template <typename Derived>
  AdaptiveImpedanceState(const Eigen::MatrixBase<Derived>& other) : Base(other) {}  // NOLINT
  template <typename Derived>
  AdaptiveImpedanceState& operator=(const Eigen::MatrixBase<Derived>& other) {
    Base::operator=(other);
    return *this;
  }

  auto theta_d_hat() { return this->template segment<P>(kThetaD); }
  auto theta_d_hat() const { return this->template segment<P>(kThetaD); }
  auto theta_k_hat() { return this->template segment<R>(kThetaK); }
  auto theta_k_hat() const { return this->template segment<R>(kThetaK); }
  auto x_fe() { return this->template segment<MF>(kXfe); }
  auto x_fe() const { return this->template segment<MF>(kXfe); }
  auto xd_fe() { return this->template segment<MF>(kXdFe); }
  auto xd_fe() const { return this->template segment<MF>(kXdFe); }
  auto w() { return this->template segment<M>(kW); }
  auto w() const { return this->template segment<M>(kW); }
  Eigen::Map<WkMatrix> W_k() { return Eigen::Map<WkMatrix>(this->data() + kWk); }
  Eigen::Map<const WkMatrix> W_k() const { return Eigen::Map<const WkMatrix>(this->data() + kWk); }
  auto w0() { return this->template segment<M>(kW0); }
  auto w0() const { return this->template segment<M>(kW0); }
  auto v_a() { return this->template segment<N>(kVa); }
  auto v_a() const { return this->template segment<N>(kVa); }
};

/// Where the law's joint acceleration comes from.
enum class AccelerationSource {
  filtered,  ///< alpha = [s/(lambda_a s + 1)] qd, [AI] Section 5
  measured   ///< Measurement::qdd, as the proof of Proposition 1 assumes
};

/// Gains of the adaptive impedance law. Diagonal gain matrices are given by their diagonals. None
/// has a default: each starts unset (NaN) and the controller rejects it ("K_D was not set").
template <typename Scalar, int M, int R, int P>
struct AdaptiveImpedanceGains {
  /// desired inertia of (11), also the weight of (17)-(19)
  Vector<Scalar, M> M_d = Vector<Scalar, M>::Constant(detail::unset<Scalar>());
  /// desired damping of (11)
  Vector<Scalar, M> B_d = Vector<Scalar, M>::Constant(detail::unset<Scalar>());
  /// desired stiffness of (11)
  Vector<Scalar, M> K_d = Vector<Scalar, M>::Constant(detail::unset<Scalar>());
  /// derivative gain of (19)
  Vector<Scalar, M> K_D = Vector<Scalar, M>::Constant(detail::unset<Scalar>());
  /// adaptation gain of (17)
  Vector<Scalar, P> Gamma_d = Vector<Scalar, P>::Constant(detail::unset<Scalar>());
  /// adaptation gain of (18)
  Vector<Scalar, R> Gamma_k = Vector<Scalar, R>::Constant(detail::unset<Scalar>());
  /// weight of the kinematic prediction error in (18)
  Vector<Scalar, M> Lambda_k = Vector<Scalar, M>::Constant(detail::unset<Scalar>());
  Scalar lambda = detail::unset<Scalar>();    ///< cut-off of the filters (5) [rad/s]
  Scalar lambda_a = detail::unset<Scalar>();  ///< time constant of the acceleration filter [s]
};

/// The task of the adaptive law: the tool point's position, as in [AI] (m = the model's task
/// dimension) ...
struct PositionTask {
  static constexpr int kRotationRows = 0;
};
/// ... or its pose (beyond the paper): the position and the tool frame's orientation, m = 6.
struct PoseTask {
  static constexpr int kRotationRows = 3;
};

/// The rotational half of the pose task's gains, isotropic (scalars: the argument of
/// docs/theory.md, "The adaptive law on the pose", needs each rotational gain to be a multiple of
/// the identity). Unset until given, like the position gains.
template <typename Scalar>
struct RotationalImpedanceGains {
  Scalar M_d = detail::unset<Scalar>();  ///< desired rotational inertia of (11) [kg m^2]
  Scalar B_d = detail::unset<Scalar>();  ///< desired rotational damping of (11) [N m s/rad]
  Scalar K_d = detail::unset<Scalar>();  ///< desired rotational stiffness of (11) [N m/rad]
  Scalar K_P = detail::unset<Scalar>();  ///< the rotational potential U_R = K_P |xi_R|^2 / 2
  Scalar K_D = detail::unset<Scalar>();  ///< the rotational derivative gain of (19)
};

/// The pose task's gains: the position rows' (AdaptiveImpedanceGains) and the rotational ones.
template <typename Scalar, int M, int R, int P>
struct AdaptivePoseImpedanceGains : AdaptiveImpedanceGains<Scalar, M, R, P> {
  RotationalImpedanceGains<Scalar> rotation;
};

namespace detail {
template <typename Scalar, int K>
struct RotationalOutput {};
/// What the pose law reports of its rotational rows.
template <typename Scalar>
struct RotationalOutput<Scalar, 3> {
  Vector<Scalar, 3> e_R = Vector<Scalar, 3>::Zero();     ///< e(R_d, R), core/rotation.hpp [rad]
  Vector<Scalar, 3> xi_R = Vector<Scalar, 3>::Zero();    ///< xi_R = e - phi_fe
  Vector<Scalar, 3> zeta_R = Vector<Scalar, 3>::Zero();  ///< zeta_R = w_d - w - d/dt phi_fe
};
}  // namespace detail

/// Safety and adaptation options of the adaptive impedance law. torque_limit must be given; the
/// other defaults change nothing of the law as published (infinite boxes, no posture term).
template <typename Scalar, int N, int R, int P>
struct AdaptiveImpedanceOptions {
  /// |u_i| <= torque_limit_i always (the safe commands too). No default: the actuator limits T_i,
  /// or infinity for a law that is not clipped (the papers' runs), as an explicit choice.
  Vector<Scalar, N> torque_limit = Vector<Scalar, N>::Constant(detail::unset<Scalar>());
  /// Readings beyond these are faults (docs/reliability.md).
  MeasurementBounds<Scalar> bounds{};
  /// J^ counts as near singular when its conditioning |det J^| / ||J^||_F^2 (about sigma_min /
  /// sigma_max near a singularity) falls below this; the inverse in (16) is then damped.
  Scalar singularity = Scalar(0.01);
  /// Box of the estimates (parameter projection): they are held inside it. Infinite: no projection.
  Vector<Scalar, P> theta_d_min =
      Vector<Scalar, P>::Constant(-std::numeric_limits<Scalar>::infinity());
  Vector<Scalar, P> theta_d_max =
      Vector<Scalar, P>::Constant(std::numeric_limits<Scalar>::infinity());
  Vector<Scalar, R> theta_k_min =
      Vector<Scalar, R>::Constant(-std::numeric_limits<Scalar>::infinity());
  Vector<Scalar, R> theta_k_max =
      Vector<Scalar, R>::Constant(std::numeric_limits<Scalar>::infinity());
  /// A redundant arm (n > m): J^-1 of (16) becomes the dynamically consistent inverse
  /// J^# = M0^-1 J^T (J M0^-1 J^T)^-1, and the posture torque tau_n = -K_q (q - q_p) - D_q qd is
  /// added through the null-space projector N^T = I - J^T J^#T, which gives it no task
  /// acceleration (with M0^ for M). Off by default (zero gains); needs n > m.
  Vector<Scalar, N> posture = Vector<Scalar, N>::Zero();            ///< q_p
  Vector<Scalar, N> posture_stiffness = Vector<Scalar, N>::Zero();  ///< diagonal of K_q
  Vector<Scalar, N> posture_damping = Vector<Scalar, N>::Zero();    ///< diagonal of D_q
  /// When M(q, theta_d^) is not positive definite (Output::inertia_estimate_positive is false):
  /// false, the law as written (the output reports it); true, delta_M of (25) is dropped for that
  /// evaluation, i.e. M^ is replaced by M0^, which validation keeps positive definite.
  bool drop_indefinite_inertia = false;
  /// The period [s] of the loop the law runs in, when it runs sampled: the constructor then
  /// rejects a K_D or posture damping whose sampled loop is unstable on the model
  /// (sampled_loop.hpp). 0: not given (a continuous-time use; no check).
  Scalar loop_period = Scalar(0);

  /// Options of a law whose command is not clipped (torque_limit infinite): the law as published,
  /// for a plant whose own actuators, or no one, limit the torque. The explicit way to say so.
  static AdaptiveImpedanceOptions unclipped() {
    AdaptiveImpedanceOptions o;
    o.torque_limit.setConstant(std::numeric_limits<Scalar>::infinity());
    return o;
  }
};

/// The adaptive impedance controller of [AI], for any model providing the parameterised kinematics,
/// dynamics and regressors of Properties 1, 3 and 4 (ictl::TwoLinkArm, ictl::ChainModel; the
/// concept is in docs/bring_your_own_robot.md). Task = PoseTask adds the tool frame's orientation
/// (a model with orientation(ws), angular_jacobian(ws) and angular_jacobian_dot_qdot(ws, qd):
/// ictl::ChainModel); AdaptivePoseImpedanceController names it.
template <class Model, class Potential = PdPotential<typename Model::Scalar, Model::kTaskDim>,
          class Task = PositionTask>
class AdaptiveImpedanceController {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = Model::kTaskDim;  ///< the position rows
  static constexpr int K = Task::kRotationRows;
  static constexpr int MT = M + K;  ///< the task's rows: m of (16)-(19)
  static constexpr int R = Model::kKinParams;
  static constexpr int P = Model::kDynParams;
  static_assert(N >= MT, "a task of more coordinates than joints");
  static_assert(K == 0 || M == 3, "the pose task needs the tool point in space (m = 3)");

  using JointVector = Vector<Scalar, N>;
  using JointMatrix = Matrix<Scalar, N, N>;
  using TaskVector = Vector<Scalar, M>;
  using JacobianType = Matrix<Scalar, M, N>;
  using FullVector = Vector<Scalar, MT>;       ///< a vector of the task's rows
  using FullJacobian = Matrix<Scalar, MT, N>;  ///< [J^; J_w] on the pose, J^ otherwise
  using KinParams = typename Model::KinParams;
  using DynParams = typename Model::DynParams;
  using State = AdaptiveImpedanceState<Scalar, N, M, R, P, MT>;
  using MeasurementType =
      std::conditional_t<K == 0, Measurement<Scalar, N, M>, PoseMeasurement<Scalar, N>>;
  using Reference = std::conditional_t<K == 0, TaskReference<Scalar, M>, PoseReference<Scalar>>;
  static constexpr int kStateSize = State::kSize;

  using Gains = std::conditional_t<K == 0, AdaptiveImpedanceGains<Scalar, M, R, P>,
                                   AdaptivePoseImpedanceGains<Scalar, M, R, P>>;
  using Options = AdaptiveImpedanceOptions<Scalar, N, R, P>;

  /// Everything one evaluation produces; `state_dot` is d/dt of the controller state.
  struct Output : detail::RotationalOutput<Scalar, K> {
    JointVector u = JointVector::Zero();      ///< commanded joint torque tau of (16)
    JointVector u_law = JointVector::Zero();  ///< tau before the clip to Options::torque_limit
    State state_dot;
    TaskVector xi = TaskVector::Zero();          ///< impedance error xi~ (10)
    TaskVector zeta = TaskVector::Zero();        ///< zeta^, estimate of d/dt xi~
    JointVector qdd_used = JointVector::Zero();  ///< alpha or the measured qdd
    ControlStatus status = ControlStatus::ok;
    /// M(q, theta_d^) positive definite at this q: false when the estimates stopped being
    /// physical (a large Gamma_d can do that); see Options::drop_indefinite_inertia.
    bool inertia_estimate_positive = true;
  };

  /// \param model     the model the law's estimates parameterise (its kinematics, dynamics and
  ///                  regressors at any theta_k, theta_d; the true values are not used)
  /// \param potential U_P of (19): PdPotential (34) or TanhPotential (Remark 1)
  /// \param gains     K_D, M_d, B_d, K_d, Gamma_d, Gamma_k, Lambda_k, lambda, lambda_a
  /// \param theta_d0  theta_d^(0); M0^ is the model's inertia at it and must be positive definite
  /// \param theta_k0  theta_k^(0)
  /// \param acceleration where qdd comes from: the filter of [AI] Section 5, or the measurement
  /// \param options   torque limits (required: Options::torque_limit, or Options::unclipped()),
  ///                  fault bounds, singularity threshold, boxes of the estimates
  /// \throws std::invalid_argument naming the violated condition: positive definite diagonal gains,
  ///         (12) b_di >= sqrt(4 k_di m_di), (20) min k_Di > max m_di, M0^ > 0, lambda, lambda_a >
  ///         0, a torque limit given and > 0.
  AdaptiveImpedanceController(const Model& model, const Potential& potential, const Gains& gains,
                              const DynParams& theta_d0, const KinParams& theta_k0,
                              AccelerationSource acceleration = AccelerationSource::filtered,
                              const Options& options = Options())
      : model_(model),
        potential_(potential),
        gains_(gains),
        theta_d0_(theta_d0),
        theta_k0_(theta_k0),
        acceleration_(acceleration),
        options_(options) {
    validate();
    rows(gains_.M_d, &RotationalImpedanceGains<Scalar>::M_d, M_d_);
    rows(gains_.B_d, &RotationalImpedanceGains<Scalar>::B_d, B_d_);
    rows(gains_.K_d, &RotationalImpedanceGains<Scalar>::K_d, K_d_);
    inv_M_d_ = M_d_.cwiseInverse();
    if (options_.loop_period > 0) {
      detail::require_stable_sampled_loop("ictl::AdaptiveImpedanceController", sampled_loop());
    }
  }

  /// The same with qdd from the filter of [AI] Section 5 (AccelerationSource::filtered).
  AdaptiveImpedanceController(const Model& model, const Potential& potential, const Gains& gains,
                              const DynParams& theta_d0, const KinParams& theta_k0,
                              const Options& options)
      : AdaptiveImpedanceController(model, potential, gains, theta_d0, theta_k0,
                                    AccelerationSource::filtered, options) {}

  const Model& model() const { return model_; }
  const Gains& gains() const { return gains_; }
  const Potential& potential() const { return potential_; }
  const DynParams& initial_dynamic_estimate() const { return theta_d0_; }
  const KinParams& initial_kinematic_estimate() const { return theta_k0_; }
  AccelerationSource acceleration_source() const { return acceleration_; }
  const Options& options() const { return options_; }
  /// The limits |u_i| <= T_i every command keeps (Options::torque_limit).
  const JointVector& torque_limits() const { return options_.torque_limit; }

  /// The sampled-loop check at Options::loop_period (no findings when it is not given): the task
  /// damping K_D (acting through M_d^-1) and, on a redundant arm with a posture damping, D_q and
  /// both together, each with T lambda, its joint and its largest stable and smooth values. A
  /// chattering damping is accepted by the constructor and reported here. For set-up and analysis
  /// (it allocates), not the real-time path.
  SampledLoopReport<Scalar, N> sampled_loop() const {
    SampledLoopReport<Scalar, N> r;
    if (!(options_.loop_period > 0)) {
      return r;
    }
    r.period = options_.loop_period;
    SampledLoopSettings<Scalar, N> settings;
    if ((options_.posture_stiffness.array() > 0).any()) {
      settings.configurations.push_back(options_.posture);
    }
    const auto qs = sampled_configurations(model_, settings);
    int axis = 0;
    AdaptiveImpedanceController task = *this;  // each damping alone (its term is linear in it)
    task.options_.posture_damping.setZero();
    r.findings.push_back(sampled_finding(task, "K_D", r.period, qs, axis));
    r.findings.back().value = gains_.K_D(axis);
    if ((options_.posture_damping.array() > 0).any()) {
      AdaptiveImpedanceController self = *this;
      self.gains_.K_D.setZero();
      r.findings.push_back(sampled_finding(self, "posture_damping", r.period, qs, axis));
      r.findings.back().value = options_.posture_damping(r.findings.back().joint);
      r.findings.push_back(
          sampled_finding(*this, "K_D and posture_damping together", r.period, qs, axis));
    }
    return r;
  }

  /// Controller state at the first tick: initial estimates, filters at rest on the first
  /// measurement (z(0) = 0, W_k(0) = 0, x_fe(0) = 0, alpha(0) = 0).
  State initial_state(const MeasurementType& m) const {
    State s;
    s.theta_d_hat() = theta_d0_;
    s.theta_k_hat() = theta_k0_;
    s.w() = m.x;
    s.v_a() = m.qd;
    return s;
  }

  /// The law and the derivative of its state, in one pass. Never throws, never allocates, and
  /// returns a finite command within the torque limits whatever the inputs (docs/reliability.md).
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    // Every check first, branch-free, then one branch to the (out-of-line) safe command: the good
    // path then builds its Output only once it is known to be needed.
    const MeasurementBounds<Scalar>& b = options_.bounds;
    const bool measured = acceleration_ == AccelerationSource::measured;
    const bool state_finite = detail::all_finite(s);
    const bool q_valid = detail::within(m.q, b.q);
    const bool readings_valid =
        detail::all_of(detail::within(m.qd, b.qd), detail::within(m.x, b.x),
                       detail::within(m.fe, b.fe), !measured || detail::within(m.qdd, b.qdd),
                       detail::within(ref.x, b.x), detail::within(ref.xd, b.qd),
                       detail::within(ref.xdd, b.qdd), rotational_inputs_valid(m, ref));
    if (!detail::all_of(state_finite, q_valid, readings_valid)) {
      return safe_command(m, s, state_finite, q_valid);
    }
    Output out;
    const typename Model::Workspace ws = model_.workspace(m.q);
    const KinParams thk =
        s.theta_k_hat().cwiseMax(options_.theta_k_min).cwiseMin(options_.theta_k_max);
    const DynParams thd =
        s.theta_d_hat().cwiseMax(options_.theta_d_min).cwiseMin(options_.theta_d_max);

    // Impedance filter (11): M_d xdd_fe + B_d xd_fe + K_d x_fe = f_e (on the pose, its rotational
    // rows are driven by the contact moment m_e).
    const FullVector fe = contact(m);
    const FullVector x_fe = s.x_fe();
    const FullVector xd_fe = s.xd_fe();
    const FullVector xdd_fe =
        inv_M_d_.cwiseProduct(fe - B_d_.cwiseProduct(xd_fe) - K_d_.cwiseProduct(x_fe));

    const FullJacobian Jh = jacobian(ws, thk);
    const JointMatrix M0 = model_.inertia(ws, theta_d0_);
    const JointMatrix M0_inv = linalg::inverse_symmetric(M0);

    out.xi = ref.x - m.x - x_fe.template head<M>();  // (10)
    out.zeta = ref.xd - Jh.template topRows<M>() * m.qd -
               xd_fe.template head<M>();  // zeta^ = xd_d - xd^ - xd_fe
    FullVector a;
    a.template head<M>() =
        ref.xdd - xdd_fe.template head<M>() +
        inv_M_d_.template head<M>().cwiseProduct(potential_.gradient(out.xi) +
                                                 gains_.K_D.cwiseProduct(out.zeta));  // (19)
    FullVector weighted;  // M_d (xi~ + zeta^), the weight of (17)-(18)
    weighted.template head<M>() = gains_.M_d.cwiseProduct(out.xi + out.zeta);
    if constexpr (K > 0) {  // the rotational rows: (10), zeta^ and (19) on the orientation
      const RotationalImpedanceGains<Scalar>& g = gains_.rotation;
      out.e_R = orientation_error(ref.q_d, Eigen::Quaternion<Scalar>(model_.orientation(ws)));
      out.xi_R = out.e_R - x_fe.template tail<3>();
      out.zeta_R = ref.w_d - Jh.template bottomRows<3>() * m.qd - xd_fe.template tail<3>();
      a.template tail<3>() =
          ref.wd_d - xdd_fe.template tail<3>() + (g.K_P * out.xi_R + g.K_D * out.zeta_R) / g.M_d;
      weighted.template tail<3>() = g.M_d * (out.xi_R + out.zeta_R);
    }

    const JointVector v_a = s.v_a();
    out.qdd_used = measured ? m.qdd : JointVector((m.qd - v_a) / gains_.lambda_a);

    // Adaptation laws (17)-(18), projected onto the box of the estimates.
    const Matrix<Scalar, MT, N> JM0_inv = Jh * M0_inv;
    const Matrix<Scalar, MT, P> Phi_d = JM0_inv * model_.dynamic_regressor(ws, m.qd, out.qdd_used);
    // The contact regressor of J^T f_e (the moment's J_w^T m_e has no uncertain parameter).
    const Matrix<Scalar, MT, R> Phi_e = JM0_inv * model_.contact_regressor(ws, m.fe);
    const typename State::WkMatrix Wk = s.W_k();
    const TaskVector z = gains_.lambda * (m.x - s.w());  // (5) from measured position
    const DynParams thd_dot =
        project(DynParams(s.theta_d_hat()),
                DynParams(gains_.Gamma_d.cwiseProduct(Phi_d.transpose() * weighted)),
                options_.theta_d_min, options_.theta_d_max);
    const KinParams thk_dot = project(
        KinParams(s.theta_k_hat()),
        KinParams(gains_.Gamma_k.cwiseProduct(
            Phi_e.transpose() * weighted -
            Wk.transpose() * gains_.Lambda_k.cwiseProduct(detail::product(Wk, thk) + s.w0() - z))),
        options_.theta_k_min, options_.theta_k_max);

    // d/dt(J^) qd, total derivative (see the header comment); J_w does not depend on theta_k.
    const Matrix<Scalar, M, R> Yk = model_.kinematic_regressor(ws, m.qd);
    FullVector Jhdot_qd;
    Jhdot_qd.template head<M>() =
        model_.jacobian_dot_qdot(ws, m.qd, thk) + detail::product(Yk, thk_dot);
    if constexpr (K > 0) {
      Jhdot_qd.template tail<3>() = model_.angular_jacobian_dot_qdot(ws, m.qd);
    }

    // (16) with delta_M of (25); J^-1 damped near a singularity.
    const JointMatrix Mh = model_.inertia(ws, thd);
    out.inertia_estimate_positive = positive_definite(Mh);
    const bool drop_delta_M = options_.drop_indefinite_inertia & !out.inertia_estimate_positive;
    out.u = M0 * inverse_times(Jh, M0_inv, FullVector(a - Jhdot_qd), out.status) +
            model_.coriolis(ws, m.qd, thd) + model_.gravity(ws, thd) + Jh.transpose() * fe;
    if constexpr (N > MT) {
      out.u += posture_torque(Jh, M0_inv, m);
    }
    if (!drop_delta_M) {
      out.u += (Mh - M0) * out.qdd_used;
    }

    State& d = out.state_dot;
    d.theta_d_hat() = thd_dot;
    d.theta_k_hat() = thk_dot;
    d.x_fe() = xd_fe;
    d.xd_fe() = xdd_fe;
    d.w() = z;  // d/dt w = lambda (x - w)
    d.W_k() = gains_.lambda * (Yk - Wk);
    d.w0() = gains_.lambda * (detail::known_velocity(model_, ws, m.qd) - s.w0());
    d.v_a() = out.qdd_used;  // d/dt v = (qd - v)/lambda_a = alpha
    if (measured) {
      d.v_a().setZero();
    }
    if (!detail::all_of(detail::all_finite(out.u), detail::all_finite(d))) {
      return hold(ControlStatus::non_finite, ws, thd);
    }
    out.u_law = out.u;
    out.u = out.u.cwiseMax(-options_.torque_limit).cwiseMin(options_.torque_limit);
    return out;
  }

  /// Projects a state onto the box of the estimates (a no-op with the default, infinite box). The
  /// integrators call it after each step (ictl::step, ictl::simulate through ClosedLoop), so the
  /// estimates stay inside their box exactly, not only up to one step's overshoot.
  void constrain(State& s) const noexcept {
    s.theta_d_hat() = s.theta_d_hat().cwiseMax(options_.theta_d_min).cwiseMin(options_.theta_d_max);
    s.theta_k_hat() = s.theta_k_hat().cwiseMax(options_.theta_k_min).cwiseMin(options_.theta_k_max);
  }

  /// The commanded torque alone.
  JointVector compute(const MeasurementType& m, const Reference& ref,
                      const State& s) const noexcept {
    return evaluate(m, ref, s).u;
  }

  /// Log columns of this controller (output contract): xi, thd, thk, then x_fe, alpha and status.
  template <class Row>
  void record(const Output& out, const State& s, Row& row) const {
    row.add("xi", out.xi);
    row.add("thd", s.theta_d_hat());
    row.add("thk", s.theta_k_hat());
    row.add("xfe", s.x_fe());
    row.add("alpha", out.qdd_used);
    row.add("status", static_cast<double>(static_cast<int>(out.status)));
    row.add("Mh_pd", out.inertia_estimate_positive ? 1.0 : 0.0);
    if constexpr (K > 0) {
      row.add("eo", out.e_R);
      row.add("xiR", out.xi_R);
    }
  }

  /// V of (31), given an evaluation at state s and the true parameters (for analysis and tests).
  Scalar lyapunov(const Output& out, const State& s, const DynParams& theta_d,
                  const KinParams& theta_k) const {
    const TaskVector& xi = out.xi;
    const TaskVector& zeta = out.zeta;
    const DynParams ed = theta_d - s.theta_d_hat();
    const KinParams ek = theta_k - s.theta_k_hat();
    const Scalar quad = xi.dot(gains_.K_D.cwiseProduct(xi)) +
                        Scalar(2) * xi.dot(gains_.M_d.cwiseProduct(zeta)) +
                        zeta.dot(gains_.M_d.cwiseProduct(zeta));
    Scalar V = Scalar(0.5) * (quad + ed.dot(ed.cwiseQuotient(gains_.Gamma_d)) +
                              ek.dot(ek.cwiseQuotient(gains_.Gamma_k))) +
               potential_.value(xi);
    if constexpr (K > 0) {  // the rotational rows of eps^T X eps, and U_R
      const RotationalImpedanceGains<Scalar>& g = gains_.rotation;
      V += Scalar(0.5) *
           ((g.K_D + g.K_P) * out.xi_R.squaredNorm() +
            Scalar(2) * g.M_d * out.xi_R.dot(out.zeta_R) + g.M_d * out.zeta_R.squaredNorm());
    }
    return V;
  }

 private:
  // A gain's full rows: the position rows', then (on the pose) the rotational scalar three times.
  void rows(const TaskVector& position, Scalar RotationalImpedanceGains<Scalar>::*rotational,
            FullVector& out) const {
    out.template head<M>() = position;
    if constexpr (K > 0) {
      out.template tail<3>().setConstant(gains_.rotation.*rotational);
    } else {
      static_cast<void>(rotational);
    }
  }

  // [f_e; m_e] on the pose, f_e otherwise.
  static FullVector contact(const MeasurementType& m) noexcept {
    if constexpr (K > 0) {
      FullVector f;
      f << m.fe, m.me;
      return f;
    } else {
      return m.fe;
    }
  }

  // [J^(q, theta_k^); J_w(q)] on the pose, J^ otherwise.
  FullJacobian jacobian(const typename Model::Workspace& ws, const KinParams& thk) const noexcept {
    if constexpr (K > 0) {
      FullJacobian J;
      J << model_.jacobian(ws, thk), model_.angular_jacobian(ws);
      return J;
    } else {
      return model_.jacobian(ws, thk);
    }
  }

  // The pose's readings and reference within their bounds (the moment as a force), q_d a unit
  // quaternion to 10 %.
  bool rotational_inputs_valid(const MeasurementType& m, const Reference& ref) const noexcept {
    if constexpr (K > 0) {
      const MeasurementBounds<Scalar>& b = options_.bounds;
      return detail::all_of(detail::within(m.me, b.fe), detail::valid_orientation(ref.q_d),
                            detail::within(ref.w_d, b.qd), detail::within(ref.wd_d, b.qdd));
    } else {
      static_cast<void>(m);
      static_cast<void>(ref);
      return true;
    }
  }

  // The safe command when the law cannot be trusted (docs/reliability.md): zero torque without a
  // usable q or state; otherwise gravity compensation with the current estimates (clipped to the
  // limits), or zero if even that is not finite. The state is frozen either way.
  Output safe_command(const MeasurementType& m, const State& s, bool state_finite,
                      bool q_valid) const {
    if (!state_finite || !q_valid) {
      Output out;
      out.status = state_finite ? ControlStatus::invalid_measurement : ControlStatus::non_finite;
      return out;
    }
    const DynParams thd =
        s.theta_d_hat().cwiseMax(options_.theta_d_min).cwiseMin(options_.theta_d_max);
    return hold(ControlStatus::invalid_measurement, model_.workspace(m.q), thd);
  }
  Output hold(ControlStatus status, const typename Model::Workspace& ws,
              const DynParams& thd) const {
    Output out;
    out.u = model_.gravity(ws, thd);
    if (!detail::all_finite(out.u)) {
      out.u.setZero();
    }
    out.u = out.u.cwiseMax(-options_.torque_limit).cwiseMin(options_.torque_limit);
    out.status = status;
    return out;
  }

  // Projection: a rate that would push an estimate out of its box is zeroed at the face.
  template <class V>
  static V project(const V& theta, V rate, const V& lo, const V& hi) {
    for (int i = 0; i < rate.size(); ++i) {
      if ((theta(i) <= lo(i) && rate(i) < 0) || (theta(i) >= hi(i) && rate(i) > 0)) {
        rate(i) = 0;
      }
    }
    return rate;
  }

  // J^-1 v, or below the conditioning threshold eps the damped least-squares solution
  // (J^T J + mu^2 I)^-1 J^T v with mu^2 = (1 - (c/eps)^2) (eps ||J||_F)^2, continuous at c = eps.
  // A redundant arm: the dynamically consistent J^# v = M0^-1 J^T (J M0^-1 J^T + mu^2 I)^-1 v,
  // mu^2 as above on the scale of J M0^-1 J^T.
  JointVector inverse_times(const FullJacobian& J, const JointMatrix& M0_inv, const FullVector& v,
                            ControlStatus& status) const {
    const Scalar F = J.squaredNorm();
    const Scalar eps = options_.singularity;
    const Scalar c = conditioning(J, F, eps);
    if constexpr (N > MT) {
      const Matrix<Scalar, N, MT> MJt = M0_inv * J.transpose();
      Matrix<Scalar, MT, MT> A = J * MJt;
      if (!(c >= eps)) {
        status = ControlStatus::singular_jacobian;
        const Scalar ratio = c / eps;
        A.diagonal().array() += (Scalar(1) - ratio * ratio) * eps * eps * A.trace() / Scalar(MT);
      }
      return MJt * linalg::solve_symmetric(A, v);
    } else {
      static_cast<void>(M0_inv);
      if (c >= eps) {
        if constexpr (N == 2) {  // c >= eps bounds the conditioning: the adjugate is exact enough
          const Scalar det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
          return JointVector(J(1, 1) * v(0) - J(0, 1) * v(1), J(0, 0) * v(1) - J(1, 0) * v(0)) /
                 det;
        } else {
          return linalg::solve(J, v);
        }
      }
      status = ControlStatus::singular_jacobian;
      const Scalar ratio = c / eps;
      const Scalar mu2 = (Scalar(1) - ratio * ratio) * eps * eps * F;
      const JointMatrix A = J.transpose() * J + mu2 * JointMatrix::Identity();
      return linalg::solve_symmetric(A, J.transpose() * v);
    }
  }

  // Symmetric A positive definite: leading minors for 2 x 2, a Cholesky factorisation otherwise.
  static bool positive_definite(const JointMatrix& A) {
    if constexpr (N == 2) {
      return detail::all_of(A(0, 0) > 0, A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) > 0);
    } else {
      return linalg::positive_definite(A);
    }
  }

  // N^T tau_n with N^T = I - J^T (J M0^-1 J^T)^-1 J M0^-1: the posture torque, with no task
  // acceleration under M0^ (damped like J^# near a singularity).
  JointVector posture_torque(const FullJacobian& J, const JointMatrix& M0_inv,
                             const MeasurementType& m) const noexcept {
    const JointVector tau = -options_.posture_stiffness.cwiseProduct(m.q - options_.posture) -
                            options_.posture_damping.cwiseProduct(m.qd);
    const Matrix<Scalar, N, MT> MJt = M0_inv * J.transpose();
    Matrix<Scalar, MT, MT> A = J * MJt;
    A.diagonal().array() += Scalar(1e-12) * A.trace() + std::numeric_limits<Scalar>::min();
    return tau - J.transpose() * linalg::solve_symmetric(A, MJt.transpose() * tau);
  }

  // |det J| / ||J||_F^2 for 2 x 2 (sigma1 sigma2 / (sigma1^2 + sigma2^2)); sigma_min / sigma_max
  // otherwise, from the eigenvalues of G = J J^T. Only "at least eps" matters above eps, so a lower
  // bound is tried first, lambda_min >= 1 / tr(G^-1) and lambda_max <= min(tr G, max row sum of
  // |G|): when it clears eps it is returned, and the eigen-decomposition (the law's costliest step
  // on a 6-row task, 30 % of it) is left for the near-singular states, where it is exact.
  static Scalar conditioning(const FullJacobian& J, Scalar F, Scalar eps) {
    if (!(F > 0)) {
      return Scalar(0);
    }
    if constexpr (N == 2 && MT == 2) {
      static_cast<void>(eps);
      return std::abs(J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0)) / F;
    } else {
      const Matrix<Scalar, MT, MT> G = J * J.transpose();
      const Scalar upper = std::min(F, G.cwiseAbs().rowwise().sum().maxCoeff());
      const Scalar lower =
          Scalar(1) / linalg::inverse_symmetric(G).trace();  // NaN or inf if singular
      if (lower > 0 && lower >= eps * eps * upper) {
        return std::sqrt(lower / upper);  // <= sigma_min / sigma_max, and >= eps
      }
      const Vector<Scalar, MT> l = linalg::symmetric_eigenvalues(G);  // ascending
      return l(MT - 1) > 0 ? std::sqrt(std::max(l(0), Scalar(0)) / l(MT - 1)) : Scalar(0);
    }
  }

  void validate() const {
    constexpr const char* where = "ictl::AdaptiveImpedanceController";
    detail::require_positive_diagonal(where, "M_d", gains_.M_d);
    detail::require_positive_diagonal(where, "B_d", gains_.B_d);
    detail::require_positive_diagonal(where, "K_d", gains_.K_d);
    detail::require_positive_diagonal(where, "K_D", gains_.K_D);
    detail::require_positive_diagonal(where, "Gamma_d", gains_.Gamma_d);
    detail::require_positive_diagonal(where, "Gamma_k", gains_.Gamma_k);
    detail::require_positive_diagonal(where, "Lambda_k", gains_.Lambda_k);
    detail::require_set(where, "lambda", gains_.lambda);
    detail::require_positive(where, "lambda", gains_.lambda);
    detail::require_set(where, "lambda_a", gains_.lambda_a);
    detail::require_positive(where, "lambda_a", gains_.lambda_a);
    for (int i = 0; i < M; ++i) {
      const Scalar bound = std::sqrt(Scalar(4) * gains_.K_d(i) * gains_.M_d(i));
      if (!(gains_.B_d(i) >= bound)) {
        detail::fail(where, ": condition (12) b_di >= sqrt(4 k_di m_di) fails for i = ", i + 1,
                     ": b_d", i + 1, " = ", gains_.B_d(i), " < sqrt(4 * ", gains_.K_d(i), " * ",
                     gains_.M_d(i), ") = ", bound);
      }
    }
    const Scalar kd_min = gains_.K_D.minCoeff();
    const Scalar md_max = gains_.M_d.maxCoeff();
    if (!(kd_min > md_max)) {
      detail::fail(where, ": condition (20) min_i k_Di > max_i m_di fails: min k_D = ", kd_min,
                   " <= max m_d = ", md_max);
    }
    model_.validate(theta_k0_, theta_d0_, where, "theta_k^(0)", "theta_d^(0)");
    const Options& o = options_;
    for (int i = 0; i < N; ++i) {
      if (std::isnan(o.torque_limit(i))) {
        detail::fail(where, ": torque_limit[", i + 1,
                     "] was not set: give Options::torque_limit the actuator limits T_i (or "
                     "infinity for an unclipped law)");
      }
      if (!(o.torque_limit(i) > 0)) {
        detail::fail(where, ": torque_limit[", i + 1, "] = ", o.torque_limit(i),
                     " must be > 0 (infinity for none)");
      }
    }
    detail::require_positive(where, "bounds.q", o.bounds.q);
    detail::require_positive(where, "bounds.qd", o.bounds.qd);
    detail::require_positive(where, "bounds.qdd", o.bounds.qdd);
    detail::require_positive(where, "bounds.x", o.bounds.x);
    detail::require_positive(where, "bounds.fe", o.bounds.fe);
    if (!(o.singularity > 0 && o.singularity < Scalar(0.5))) {
      detail::fail(where, ": singularity = ", o.singularity, " must lie in (0, 0.5)");
    }
    detail::require_all_non_negative(where, "posture_stiffness", o.posture_stiffness);
    detail::require_all_non_negative(where, "posture_damping", o.posture_damping);
    detail::require_all_finite(where, "posture_stiffness", o.posture_stiffness);
    detail::require_all_finite(where, "posture_damping", o.posture_damping);
    detail::require_all_finite(where, "posture", o.posture);
    if (N == MT &&
        ((o.posture_stiffness.array() > 0).any() || (o.posture_damping.array() > 0).any())) {
      detail::fail(where, ": the posture term needs a redundant arm (n = ", N, " > m = ", MT, ")");
    }
    if constexpr (K > 0) {
      validate_rotation(where);
    }
    if (!(o.loop_period == 0 || valid_period(o.loop_period))) {
      detail::fail(where, ": loop_period = ", o.loop_period, " must be 0 (not given) or in (0, ",
                   longest_period<Scalar>(), "] s");
    }
    check_box(where, "theta_d", o.theta_d_min, o.theta_d_max, theta_d0_);
    check_box(where, "theta_k", o.theta_k_min, o.theta_k_max, theta_k0_);
  }

  // The rotational gains: set, positive and finite; (12) on the rotational filter; K_D > M_d,
  // which is what X > 0 of (31) needs of the rotational rows (Schur complement, as (20)).
  void validate_rotation(const char* where) const {
    const RotationalImpedanceGains<Scalar>& g = gains_.rotation;
    const std::pair<const char*, Scalar> named[] = {{"rotation.M_d", g.M_d},
                                                    {"rotation.B_d", g.B_d},
                                                    {"rotation.K_d", g.K_d},
                                                    {"rotation.K_P", g.K_P},
                                                    {"rotation.K_D", g.K_D}};
    for (const auto& [name, value] : named) {
      detail::require_set(where, name, value);
      detail::require_positive(where, name, value);
    }
    const Scalar bound = std::sqrt(Scalar(4) * g.K_d * g.M_d);
    if (!(g.B_d >= bound)) {
      detail::fail(where, ": condition (12) on the rotation fails: rotation.B_d = ", g.B_d,
                   " < sqrt(4 * ", g.K_d, " * ", g.M_d, ") = ", bound);
    }
    if (!(g.K_D > g.M_d)) {
      detail::fail(where, ": rotation.K_D = ", g.K_D, " must exceed rotation.M_d = ", g.M_d,
                   " (X > 0 of (31), as (20))");
    }
  }

  template <class V>
  static void check_box(const char* where, const char* name, const V& lo, const V& hi,
                        const V& initial) {
    for (int i = 0; i < lo.size(); ++i) {
      if (std::isnan(lo(i)) || std::isnan(hi(i)) || !(lo(i) <= hi(i))) {
        detail::fail(where, ": ", name, "_min[", i + 1, "] = ", lo(i), " must be <= ", name,
                     "_max[", i + 1, "] = ", hi(i));
      }
      if (!(initial(i) >= lo(i) && initial(i) <= hi(i))) {
        detail::fail(where, ": ", name, "^(0)[", i + 1, "] = ", initial(i),
                     " lies outside its box [", lo(i), ", ", hi(i), "]");
      }
    }
  }

  Model model_;
  Potential potential_;
  Gains gains_;
  DynParams theta_d0_;
  KinParams theta_k0_;
  AccelerationSource acceleration_;
  Options options_;
  FullVector M_d_, B_d_, K_d_, inv_M_d_;  // (11)'s gains on every row of the task
};

/// The adaptive impedance law on the pose of the tool (position and orientation, m = 6): square on
/// a 6-joint arm, redundant (with the posture term) on a 7-joint one.
template <class Model, class Potential = PdPotential<typename Model::Scalar, Model::kTaskDim>>
using AdaptivePoseImpedanceController = AdaptiveImpedanceController<Model, Potential, PoseTask>;

}  // namespace ictl
