// Saturating stiffness control with bounded inputs, [SS] (9) applied in joint space by (7):
//
//   u = J^T(q) u_x,   u_x = -s_d(xbar, xd) - s_P(K_P xbar) + g_x,   xbar = x - x_d,
//
// so u = J^T(q) [-s_d(xbar, xd) - s_P(K_P xbar)] + g(q), with s_P = (sigma_P1, ..., sigma_Pp)
// strictly increasing generalized saturations of bounds M_Pj and
//
//   SP-SD (20): s_d = s_D(K_D xd),                    bounds: sqrt(sum (M_Pj + M_Dj)^2) < u_M  (22)
//   SPD   (23): s_d = s_P(K_P xbar + K_D xd) - s_P(K_P xbar),   sqrt(sum M_Pj^2) < u_M       (24)
//
// with u_M = min_i (T_i - B_gi)/B_Ji (19). Then |u_i| < T_i (16) for every state: the actuator
// saturation (2) never engages. Remark 2 notes (19) is only sufficient; the design check reports
// both readings, and a controller that fails (22)/(24) is built only when its user opts into
// Remark 2 (then the largest (T_i - B_gi)/B_Ji must still exceed the bound).
//
// A redundant arm (n > m, beyond the paper) may add a null-space torque P(q) tau_0 with |tau_0| <=
// M_N (Gains): the design check then reads u_M = min_i (T_i - B_gi - M_N)/B_Ji, and the bound holds
// with it (docs/theory.md).
//
// Given the loop's period (Gains::loop_period), the constructor also checks the sampled loop of
// the damping K_D and k_N on the model's inertia (controllers/sampled_loop.hpp): an unstable one is
// rejected, a chattering one reported by sampled_loop().
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "ictl/controllers/sampled_loop.hpp"
#include "ictl/controllers/stiffness_design.hpp"
#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/saturation/functions.hpp"

namespace ictl {

/// The controller of [SS] for any model with position, jacobian, gravity, gravity_bound and
/// jacobian_bound (ictl::Rotradi, ictl::Scara). Stateless: kStateSize = 0.
template <class Model, class SatP = LinearTanhSaturation<typename Model::Scalar>,
          class SatD = HardSaturation<typename Model::Scalar>>
class SaturatingStiffnessController {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int N = Model::kDof;
  static constexpr int M = Model::kTaskDim;
  static_assert(SatP::strictly_increasing(), "(10): the sigma_Pj must be strictly increasing");

  using JointVector = Vector<Scalar, N>;
  using TaskVector = Vector<Scalar, M>;
  using State = Vector<Scalar, 0>;
  static constexpr int kStateSize = 0;
  using MeasurementType = Measurement<Scalar, N, M>;
  using Reference = TaskReference<Scalar, M>;

  /// K_P, K_D and T have no default: they start unset (NaN) and the controller rejects them ("K_D
  /// was not set"). The form defaults to SP-SD and the rule to the guaranteed reading of (19).
  struct Gains {
    StiffnessForm form = StiffnessForm::sp_sd;
    TaskVector K_P = TaskVector::Constant(detail::unset<Scalar>());  ///< diagonal of K_P [N/m]
    TaskVector K_D = TaskVector::Constant(detail::unset<Scalar>());  ///< diagonal of K_D [N s/m]
    JointVector T = JointVector::Constant(detail::unset<Scalar>());  ///< limits T_i of (2)
    DesignRule rule = DesignRule::sufficient;
    /// Readings beyond these are faults (docs/reliability.md).
    MeasurementBounds<Scalar> bounds{};
    /// |xbar_j| the user accepts at rest; static_accuracy() warns beyond it (default 1 mm).
    TaskVector accuracy_tolerance = TaskVector::Constant(Scalar(1e-3));
    /// A redundant arm (n > m): the null-space torque P(q) tau_0 added to (7), with P = I - J^T
    /// (J J^T + mu^2 I)^-1 J and tau_0 = -k_N qd - k_q (q - posture) scaled down to |tau_0| <=
    /// M_N (2-norm). Off by default (k_N = k_q = 0); M_N enters the design check.
    Scalar null_damping = 0;                    ///< k_N [N m s/rad]
    Scalar posture_stiffness = 0;               ///< k_q [N m/rad]
    JointVector posture = JointVector::Zero();  ///< the posture q_p the term pulls towards
    Scalar null_bound = 0;                      ///< M_N [N m]: |tau_0| <= M_N
    /// The period [s] of the loop the law runs in, when it runs sampled: the constructor then
    /// rejects a damping whose sampled loop is unstable on the model (sampled_loop.hpp). 0: not
    /// given (a continuous-time use; no check).
    Scalar loop_period = 0;
  };

  struct Output {
    JointVector u = JointVector::Zero();   ///< command of (7)
    State state_dot;                       ///< empty: the law has no state
    TaskVector u_x = TaskVector::Zero();   ///< task-space command without g_x: -s_d - s_P
    TaskVector xbar = TaskVector::Zero();  ///< x - x_d
    ControlStatus status = ControlStatus::ok;
  };

  /// \throws std::invalid_argument for non positive definite K_P, K_D, limits T_i <= B_gi, or a
  ///         design that fails (22)/(24) under the chosen rule (the message gives both readings).
  SaturatingStiffnessController(const Model& model, const Gains& gains,
                                const std::array<SatP, M>& s_P, const std::array<SatD, M>& s_D)
      : model_(model), gains_(gains), s_P_(s_P), s_D_(s_D) {
    constexpr const char* where = "ictl::SaturatingStiffnessController";
    detail::require_positive_diagonal(where, "K_P", gains.K_P);
    detail::require_positive_diagonal(where, "K_D", gains.K_D);
    detail::require_positive_diagonal(where, "T", gains.T);
    detail::require_positive(where, "bounds.q", gains.bounds.q);
    detail::require_positive(where, "bounds.qd", gains.bounds.qd);
    detail::require_positive(where, "bounds.x", gains.bounds.x);
    for (int j = 0; j < M; ++j) {
      if (!(gains.accuracy_tolerance(j) > 0)) {
        detail::fail(where, ": accuracy_tolerance[", j + 1, "] = ", gains.accuracy_tolerance(j),
                     " must be > 0 (infinity for none)");
      }
    }
    detail::require_non_negative(where, "null_damping", gains.null_damping);
    detail::require_non_negative(where, "posture_stiffness", gains.posture_stiffness);
    detail::require_non_negative(where, "null_bound", gains.null_bound);
    detail::require_all_finite(where, "posture", gains.posture);
    const bool null_term = gains.null_damping > 0 || gains.posture_stiffness > 0;
    if (null_term && N == M) {
      detail::fail(where, ": the null-space term needs a redundant arm (n = ", N, " > m = ", M,
                   ")");
    }
    if (null_term != (gains.null_bound > 0)) {
      detail::fail(where, ": null_bound = ", gains.null_bound,
                   null_term ? " must be > 0 when the null-space term is on"
                             : " is set but the null-space term is off (k_N = k_q = 0)");
    }
    const Scalar B_n = gains.null_bound;
    // References: a chain returns its bounds by reference, a closed form by value (kept alive).
    const auto& B_g = model.gravity_bound();
    const auto& B_J = model.jacobian_bound();
    // Every product of a gain with a valid reading must be finite: |xbar_j| <= 2 bounds.x, |xd_j|
    // <= sum_i B_Ji bounds.qd, |qd_i| <= bounds.qd, |q_i - q_p,i| <= 2 bounds.q (an overflow there
    // would reach a saturation as +-Inf or NaN and be cut to a wrong bound).
    const Scalar e_max = 2 * gains.bounds.x, v_max = B_J.sum() * gains.bounds.qd;
    for (int j = 0; j < M; ++j) {
      if (!std::isfinite(gains.K_P(j) * e_max + gains.K_D(j) * v_max)) {
        detail::fail(where, ": K_P[", j + 1, "] = ", gains.K_P(j), " and K_D[", j + 1,
                     "] = ", gains.K_D(j),
                     " overflow at the largest valid reading (|xbar| = ", e_max,
                     " m, |xd| = ", v_max, " m/s): lower them or bounds.x, bounds.qd");
      }
    }
    const Scalar root_n = std::sqrt(Scalar(N));
    if (!std::isfinite(root_n * (gains.null_damping * gains.bounds.qd +
                                 gains.posture_stiffness * 2 * gains.bounds.q))) {
      detail::fail(where, ": null_damping = ", gains.null_damping,
                   " and posture_stiffness = ", gains.posture_stiffness,
                   " overflow at the largest valid reading: lower them or bounds.q, bounds.qd");
    }
    for (int i = 0; i < N; ++i) {
      if (!(gains.T(i) > B_g(i) + B_n)) {
        detail::fail(where, ": T_", i + 1, " = ", gains.T(i), " must exceed the gravity bound B_g",
                     i + 1, " = ", B_g(i), B_n > 0 ? " plus the null-space bound" : "", " (19)");
      }
    }
    if (!(gains.loop_period == 0 || valid_period(gains.loop_period))) {
      detail::fail(where, ": loop_period = ", gains.loop_period,
                   " must be 0 (not given) or in (0, ", longest_period<Scalar>(), "] s");
    }
    design_ = saturation_design<Scalar, N, M>(gains.T, B_g, B_J, bounds(s_P), bounds(s_D),
                                              gains.form, B_n);
    if (!design_.sufficient()) {
      if (gains.rule == DesignRule::sufficient) {
        detail::fail(where,
                     ": the saturation bounds do not guarantee |u_i| < T_i: ", design_.report(),
                     ". Lower M_P/M_D (which also lowers the force against friction: see "
                     "static_accuracy()), "
                     "or opt into Remark 2 with DesignRule::remark2");
      }
      if (!design_.remark2()) {
        detail::fail(where,
                     ": the saturation bounds fail even the Remark 2 reading: ", design_.report());
      }
    }
    if (gains.loop_period > 0) {
      detail::require_stable_sampled_loop(where, sampled_loop());
    }
  }

  /// The sampled-loop check at Gains::loop_period (no findings when it is not given): K_D and,
  /// on a redundant arm with a null-space damping, k_N and both together, each with T lambda, its
  /// joint and its largest stable and smooth values. A chattering damping is accepted by the
  /// constructor and reported here. For set-up and analysis (it allocates), not the real-time path.
  SampledLoopReport<Scalar, N> sampled_loop() const {
    SampledLoopReport<Scalar, N> r;
    if (!(gains_.loop_period > 0)) {
      return r;
    }
    r.period = gains_.loop_period;
    if constexpr (!detail::has_inertia<Model>::value) {
      detail::fail(
          "ictl::SaturatingStiffnessController: loop_period is given, but the sampled-loop "
          "check needs the model's inertia(ws), which this model does not have");
    } else {
      SampledLoopSettings<Scalar, N> settings;
      if (gains_.posture_stiffness > 0) {
        settings.configurations.push_back(gains_.posture);  // where the posture term is at rest
      }
      const auto qs = sampled_configurations(model_, settings);
      int axis = 0;
      SaturatingStiffnessController task = *this;  // each damping alone (its term is linear in it)
      task.gains_.null_damping = 0;
      r.findings.push_back(sampled_finding(task, "K_D", r.period, qs, axis));
      r.findings.back().value = gains_.K_D(axis);
      if (gains_.null_damping > 0) {
        SaturatingStiffnessController self = *this;
        self.gains_.K_D.setZero();
        r.findings.push_back(sampled_finding(self, "null_damping", r.period, qs, axis));
        r.findings.back().value = gains_.null_damping;
        r.findings.push_back(
            sampled_finding(*this, "K_D and null_damping together", r.period, qs, axis));
      }
    }
    return r;
  }

  const Model& model() const { return model_; }
  const Gains& gains() const { return gains_; }
  /// The limits |u_i| <= T_i every command keeps (Gains::T).
  const JointVector& torque_limits() const { return gains_.T; }
  const SaturationDesign<Scalar, N>& design() const { return design_; }
  const std::array<SatP, M>& s_P() const { return s_P_; }
  const std::array<SatD, M>& s_D() const { return s_D_; }

  State initial_state(const MeasurementType& /*m*/) const { return State(); }

  /// The static accuracy of this design at configuration q against the Coulomb levels of the
  /// model's friction (stiffness_design.hpp), with the tolerance of the gains. For analysis, not
  /// the real-time path.
  StaticAccuracy<Scalar, M> static_accuracy(const JointVector& q) const {
    const auto& f = model_.friction();
    const JointVector F = f.coulomb_positive().cwiseMax(f.coulomb_negative());
    StaticAccuracy<Scalar, M> a;
    a.force = friction_residual_bound<Scalar, N, M>(model_.jacobian(model_.workspace(q)), F);
    for (int j = 0; j < M; ++j) {
      a.position(j) = a.force(j) < s_P_[j].bound() ? s_P_[j].inverse(a.force(j)) / gains_.K_P(j)
                                                   : std::numeric_limits<Scalar>::infinity();
    }
    a.tolerance = gains_.accuracy_tolerance;
    return a;
  }

  /// The law. Never throws, never allocates; the command is finite and |u_i| <= T_i whatever the
  /// inputs: by the design's bound when it holds, and by clipping to T_i otherwise (Remark 2).
  Output evaluate(const MeasurementType& m, const Reference& ref,
                  const State& /*s*/) const noexcept {
    bool q_valid = false;
    if (!readings_valid(m, ref, q_valid)) {
      return safe_command(m, q_valid);
    }
    return evaluate_valid(m, ref, model_.workspace(m.q));
  }

  /// evaluate() at the workspace of m.q the caller has already computed (ws =
  /// model().workspace(m.q)): a law built on this one (the pose law) shares it.
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& /*s*/,
                  const typename Model::Workspace& ws) const noexcept {
    bool q_valid = false;
    if (!readings_valid(m, ref, q_valid)) {
      return safe_command(m, q_valid);
    }
    return evaluate_valid(m, ref, ws);
  }

 private:
  bool readings_valid(const MeasurementType& m, const Reference& ref,
                      bool& q_valid) const noexcept {
    const MeasurementBounds<Scalar>& b = gains_.bounds;
    q_valid = detail::within(m.q, b.q);
    const bool others = detail::all_of(detail::within(m.qd, b.qd), detail::within(m.x, b.x),
                                       detail::within(ref.x, b.x), within_bounds_range(m.q));
    return detail::all_of(q_valid, others);
  }

  Output evaluate_valid(const MeasurementType& m, const Reference& ref,
                        const typename Model::Workspace& ws) const noexcept {
    Output out;
    const Matrix<Scalar, M, N> J = model_.jacobian(ws);
    const TaskVector xd = J * m.qd;
    out.xbar = m.x - ref.x;
    const TaskVector kx = gains_.K_P.cwiseProduct(out.xbar);
    const TaskVector kv = gains_.K_D.cwiseProduct(xd);
    if (gains_.form == StiffnessForm::sp_sd) {
      for (int j = 0; j < M; ++j) {  // (20): -s_D(K_D xd) - s_P(K_P xbar)
        out.u_x(j) = -s_D_[j](kv(j)) - s_P_[j](kx(j));
      }
    } else {
      for (int j = 0; j < M; ++j) {  // (23): -s_P(K_P xbar + K_D xd)
        out.u_x(j) = -s_P_[j](kx(j) + kv(j));
      }
    }
    const JointVector g = model_.gravity(ws);
    out.u = J.transpose() * out.u_x + g;  // (7) with J^T g_x = g
    if constexpr (N > M) {
      out.u += null_space_torque(J, m);
    }
    // The saturations take NaN to 0: their arguments are checked, not only the command.
    if (!detail::all_of(detail::all_finite(kx), detail::all_finite(kv),
                        detail::all_finite(out.u))) {
      out.u = safe_torque(g);
      out.status = ControlStatus::non_finite;
      return out;
    }
    out.u = clip(out.u);
    return out;
  }

 public:
  JointVector compute(const MeasurementType& m, const Reference& ref) const noexcept {
    return evaluate(m, ref, State()).u;
  }

  /// sum_j integral_0^{xbar_j} sigma_Pj(k_Pj r) dr: the potential of the proportional action in
  /// (29).
  Scalar proportional_potential(const TaskVector& xbar) const {
    Scalar v(0);
    for (int j = 0; j < M; ++j) {
      v += s_P_[j].integral(gains_.K_P(j) * xbar(j)) / gains_.K_P(j);
    }
    return v;
  }

  /// The equilibrium offset xbar* of (26)-(27) against an environment: solves
  /// f_e(x_d + xbar) + s_P(K_P xbar) = 0 by Newton's method (for analysis, not the real-time path).
  template <class Environment>
  TaskVector equilibrium(const Environment& env, const TaskVector& x_d) const {
    TaskVector xbar = TaskVector::Zero();
    for (int it = 0; it < 100; ++it) {
      const TaskVector x = x_d + xbar;
      TaskVector F = env.force(x, TaskVector::Zero());
      Matrix<Scalar, M, M> dF = env.force_gradient(x);
      for (int j = 0; j < M; ++j) {
        F(j) += s_P_[j](gains_.K_P(j) * xbar(j));
        dF(j, j) += s_P_[j].derivative(gains_.K_P(j) * xbar(j)) * gains_.K_P(j);
      }
      const TaskVector step = linalg::solve(dF, F);
      xbar -= step;
      if (step.norm() < Scalar(1e-14)) {
        break;
      }
    }
    return xbar;
  }

  /// V of (29) against the contact model actually used: 1/2 qd^T M qd (= 1/2 xd^T M_x xd) plus the
  /// proportional potential plus the contact potential, minus V_0, the value of the last two at the
  /// equilibrium (26)-(27) for the current x_d (the garbled V_0 of the paper, rebuilt).
  template <class Environment>
  Scalar lyapunov(const MeasurementType& m, const Reference& ref, const Output& out,
                  const Environment& env) const {
    const TaskVector xbar_star = equilibrium(env, ref.x);
    const Scalar V0 = proportional_potential(xbar_star) + env.potential(ref.x + xbar_star);
    const Matrix<Scalar, N, N> Mq = model_.inertia(model_.workspace(m.q));
    return Scalar(0.5) * m.qd.dot(Mq * m.qd) + proportional_potential(out.xbar) +
           env.potential(m.x) - V0;
  }

  /// s_P(K_P xbar): the proportional action, which (26) balances against f_e at rest.
  TaskVector proportional_action(const TaskVector& xbar) const {
    TaskVector a;
    for (int j = 0; j < M; ++j) {
      a(j) = s_P_[j](gains_.K_P(j) * xbar(j));
    }
    return a;
  }

  template <class Row>
  void record(const Output& out, const State& /*s*/, Row& row) const {
    row.add("xbar", out.xbar);
    row.add("ux", out.u_x);
    row.add("status", static_cast<double>(static_cast<int>(out.status)));
  }

 private:
  // P tau_0 of the redundant arm (see Gains): |tau_0| <= M_N, and P, symmetric with eigenvalues in
  // [0, 1], has rows of norm <= 1, so |(P tau_0)_i| <= M_N = B_n whatever the configuration. The
  // damping part -c(qd) P qd with c >= 0 only removes energy (qd^T P qd >= 0), so V of (29) still
  // decreases; the posture part keeps the bound but is not covered by (29) (docs/theory.md).
  JointVector null_space_torque(const Matrix<Scalar, M, N>& J,
                                const MeasurementType& m) const noexcept {
    JointVector tau0 =
        -gains_.null_damping * m.qd - gains_.posture_stiffness * (m.q - gains_.posture);
    const Scalar n = tau0.stableNorm();  // no overflow of the squares
    if (n > gains_.null_bound) {
      tau0 *= gains_.null_bound / n;
    }
    // mu^2 = 1e-12 ||J||_F^2: keeps J J^T invertible through a singularity at no visible cost.
    Matrix<Scalar, M, M> A = J * J.transpose();
    A.diagonal().array() += Scalar(1e-12) * J.squaredNorm() + std::numeric_limits<Scalar>::min();
    return tau0 - J.transpose() * linalg::solve_symmetric(A, J * tau0);
  }

  // The design's B_g and B_J hold where the model certified them (a prismatic joint's stroke);
  // beyond it the bound (16) is not guaranteed, so such a reading is a fault.
  bool within_bounds_range(const JointVector& q) const noexcept {
    if constexpr (detail::has_bounds_range<Model>::value) {
      return (q.cwiseAbs().array() <= model_.bounds_range().array()).all();
    } else {
      static_cast<void>(q);
      return true;
    }
  }

  // |u_i| <= T_i: a no-op where the design's bound holds, the guarantee where it does not.
  JointVector clip(const JointVector& u) const { return u.cwiseMax(-gains_.T).cwiseMin(gains_.T); }

  // The safe command on a faulty reading or a non-finite law (docs/reliability.md): gravity
  // compensation within T, or zero torque without a usable q or a finite gravity torque.
  JointVector safe_torque(const JointVector& g) const noexcept {
    return detail::all_finite(g) ? clip(g) : JointVector::Zero();
  }

  Output safe_command(const MeasurementType& m, bool q_valid) const {
    Output out;
    out.status = ControlStatus::invalid_measurement;
    if (q_valid) {
      out.u = safe_torque(model_.gravity(model_.workspace(m.q)));
    }
    return out;
  }

  template <class Sat>
  static TaskVector bounds(const std::array<Sat, M>& s) {
    TaskVector b;
    for (int j = 0; j < M; ++j) {
      b(j) = s[j].bound();
    }
    return b;
  }

  Model model_;
  Gains gains_;
  std::array<SatP, M> s_P_;
  std::array<SatD, M> s_D_;
  SaturationDesign<Scalar, N> design_;
};

}  // namespace ictl
