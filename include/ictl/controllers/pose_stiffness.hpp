// [SS]'s saturating stiffness law on the pose of the tool (beyond the paper): the position part is
// the law of saturating_stiffness.hpp, unchanged, and a rotational part in its spirit holds the
// tool frame at an orientation R_d with a saturating rotational stiffness and damping,
//
//   u = u_SS(q, qd, x_d; T') + J_w^T(q) m,
//   m = sigma_R(k_R |e|) e / |e| - sigma_W(k_W |w|) w / |w|,   e = e(R_d, R(q)),   w = J_w(q) qd,
//
// with e the orientation error of core/rotation.hpp (R_d = exp([e]x) R, |e| <= pi), J_w the
// angular rows (w the tool frame's angular velocity, base frame) and sigma_R, sigma_W strictly
// increasing saturations of bounds M_R, M_W [N m] acting on the norms. Entry i of J_w^T m is
// z_i . m, so |(J_w^T m)_i| <= |m| <= M_R + M_W on a revolute joint and 0 on a prismatic one: the
// position part is designed ((19), (22)/(24), the null-space bound) against T'_i = T_i - (M_R +
// M_W) on each revolute joint, and then |u_i| < T_i for every state, as (16).
//
// R_d is the reference's q_d (PoseReference); like x_d it is a set point of the law: w_d and wd_d
// are not used.
//
// The 5-row task (RotationTask::tilt, for a tool whose roll does not matter): only the direction
// a = R(q) s of a tool axis s is held at a_d = R_d s, with e = tilt_error(a_d, a)
// (core/rotation.hpp, the shortest rotation from a to a_d, |e| = angle(a, a_d)) and the damping on
// w_perp = w - (a . w) a, the angular velocity that tilts the axis; the roll about a is left to the
// null-space term.
//
// Stability (x_d and R_d set points): V = V (29) + U_R(|e|), U_R(a) = int_0^a sigma_R(k_R r) dr.
// With dR/dt = [w]x R and R_d constant, d|e|/dt = -(e / |e|) . w, so the power w . sigma_R e/|e| of
// the rotational stiffness cancels dU_R/dt, and dV/dt is (29)'s minus sigma_W(k_W |w|) |w| <= 0
// (docs/theory.md, "The pose"). At |e| = pi the short way is ambiguous; U_R is at its maximum
// there and V still does not increase. The tilt task: da/dt = w x a gives d|e|/dt = -(e / |e|) . w
// as well, and the damping's power is -sigma_W(k_W |w_perp|) |w_perp| <= 0.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/core/pose.hpp"

namespace ictl {

/// Which rotational rows a pose law holds: the whole orientation (3 rows, a 6-row task) or the
/// direction of one tool axis (2 rows, a 5-row task: the roll about the axis is free).
enum class RotationTask { full, tilt };

/// The pose law for a model with, beside the position law's members, orientation(ws),
/// angular_jacobian(ws) and prismatic_joints() (ictl::ChainModel).
template <class Model, class SatP = LinearTanhSaturation<typename Model::Scalar>,
          class SatD = HardSaturation<typename Model::Scalar>>
class SaturatingPoseStiffnessController {
 public:
  using Position = SaturatingStiffnessController<Model, SatP, SatD>;
  using Scalar = typename Model::Scalar;
  static constexpr int N = Position::N;
  static constexpr int M = Position::M;
  static constexpr int kStateSize = 0;
  using JointVector = typename Position::JointVector;
  using TaskVector = typename Position::TaskVector;
  using State = typename Position::State;
  using MeasurementType = PoseMeasurement<Scalar, N>;
  using Reference = PoseReference<Scalar>;
  using Vec3 = Vector<Scalar, 3>;
  using Mat3 = Matrix<Scalar, 3, 3>;

  /// The rotational gains, unset until given; with k_R = k_W = 0 the moment is zero and the
  /// command is the position law's.
  struct RotationGains {
    Scalar K_R = detail::unset<Scalar>();    ///< k_R >= 0 [N m/rad]
    Scalar K_W = detail::unset<Scalar>();    ///< k_W >= 0 [N m s/rad]
    RotationTask task = RotationTask::full;  ///< the whole orientation, or the tilt of `axis`
    Vec3 axis = Vec3::UnitZ();               ///< the tilt task's tool axis s (tool frame)
  };

  struct Output : Position::Output {
    Vec3 e_R = Vec3::Zero();  ///< the orientation error e (rotation vector, base frame) [rad]
    Vec3 m_R = Vec3::Zero();  ///< the moment m of the rotational part [N m]
  };

  /// \param model    the arm (the law keeps a copy)
  /// \param gains    the position law's gains with the limits T_i of the whole command
  /// \param s_P      the position law's proportional saturations
  /// \param s_D      the position law's damping saturations
  /// \param rotation k_R, k_W
  /// \param s_R      the rotational stiffness's saturation (bound M_R on its moment's norm)
  /// \param s_W      the rotational damping's saturation (bound M_W)
  /// \throws std::invalid_argument for an unset or invalid k_R or k_W, a tilt axis that is zero or
  ///         not finite, T_i <= M_R + M_W on a revolute joint, or a position design that fails
  ///         against T' (the message says which)
  SaturatingPoseStiffnessController(const Model& model, const typename Position::Gains& gains,
                                    const std::array<SatP, M>& s_P, const std::array<SatD, M>& s_D,
                                    const RotationGains& rotation, const SatP& s_R, const SatD& s_W)
      : position_(model, reduced(model, gains, s_R, s_W), s_P, s_D),
        T_(gains.T),
        rot_(rotation),
        s_R_(s_R),
        s_W_(s_W) {
    constexpr const char* where = "ictl::SaturatingPoseStiffnessController";
    detail::require_set(where, "K_R", rotation.K_R);
    detail::require_set(where, "K_W", rotation.K_W);
    detail::require_non_negative(where, "K_R", rotation.K_R);
    detail::require_non_negative(where, "K_W", rotation.K_W);
    detail::require_finite(where, "K_R", rotation.K_R);
    detail::require_finite(where, "K_W", rotation.K_W);
    if (rotation.task == RotationTask::tilt) {
      if (!detail::all_finite(rotation.axis) || !(rotation.axis.norm() > Scalar(0))) {
        detail::fail(where, ": the tilt task's axis must be a finite non-zero vector");
      }
      rot_.axis = rotation.axis.normalized();
    }
    const Scalar w_max = std::sqrt(Scalar(N)) * gains.bounds.qd;  // |J_w qd| <= sqrt(n) |qd|_inf
    if (!std::isfinite(rotation.K_R * Scalar(M_PI) + rotation.K_W * w_max)) {
      detail::fail(where, ": K_R = ", rotation.K_R, " and K_W = ", rotation.K_W,
                   " overflow at the largest valid reading: lower them or bounds.qd");
    }
    if (gains.loop_period > 0) {
      detail::require_stable_sampled_loop(where, sampled_loop());
    }
  }

  const Model& model() const { return position_.model(); }
  /// The position law inside, designed against T'.
  const Position& position() const { return position_; }
  const RotationGains& rotation() const { return rot_; }
  /// M_R + M_W: the largest |m|, budgeted on every revolute joint.
  Scalar rotational_bound() const { return s_R_.bound() + s_W_.bound(); }
  /// The limits |u_i| <= T_i every command keeps.
  const JointVector& torque_limits() const { return T_; }
  /// The position part's design, against T'_i = T_i - (M_R + M_W) on the revolute joints.
  const SaturationDesign<Scalar, N>& design() const { return position_.design(); }
  State initial_state(const MeasurementType& m) const { return position_.initial_state(m); }

  /// The law. Never throws, never allocates; the command is finite and |u_i| <= T_i whatever the
  /// inputs. A reading the position law refuses gives its safe command (within T'); so does a q_d
  /// that is not a unit quaternion (to 10 %).
  Output evaluate(const MeasurementType& m, const Reference& ref, const State& s) const noexcept {
    const auto& model = position_.model();
    const typename Model::Workspace ws = model.workspace(m.q);  // shared with the position law
    Output out;
    static_cast<typename Position::Output&>(out) = position_.evaluate(m, ref, s, ws);
    if (out.status != ControlStatus::ok) {
      return out;
    }
    if (!detail::valid_orientation(ref.q_d)) {
      return safe(ws, ControlStatus::invalid_measurement);
    }
    const Matrix<Scalar, 3, N> Jw = model.angular_jacobian(ws);
    rotational(ws, Jw, m.qd, ref.q_d, out.e_R, out.m_R);
    const JointVector u = out.u + Jw.transpose() * out.m_R;
    if (!detail::all_of(detail::all_finite(out.m_R), detail::all_finite(u))) {
      return safe(ws, ControlStatus::non_finite);
    }
    out.u = clip(u);
    return out;
  }

  JointVector compute(const MeasurementType& m, const Reference& ref) const noexcept {
    return evaluate(m, ref, State()).u;
  }

  /// V of (29) plus U_R(|e|) = int_0^|e| sigma_R(k_R r) dr, against the contact model used.
  template <class Environment>
  Scalar lyapunov(const MeasurementType& m, const Reference& ref, const Output& out,
                  const Environment& env) const {
    const Scalar a = out.e_R.norm();
    const Scalar U_R = rot_.K_R > 0 ? s_R_.integral(rot_.K_R * a) / rot_.K_R : Scalar(0);
    return position_.lyapunov(m, ref, out, env) + U_R;
  }
  /// The position part's equilibrium (26) against an environment (a point contact exerts no
  /// moment: the rotational part rests at e = 0).
  template <class Environment>
  TaskVector equilibrium(const Environment& env, const TaskVector& x_d) const {
    return position_.equilibrium(env, x_d);
  }
  /// The rotational half of the equilibrium in contact (docs/theory.md, "The pose"): at rest the
  /// rotational moment balances the contact moment m_e, sigma_R(k_R |e*|) e*/|e*| = m_e, so
  /// e* = sigma_R^-1(|m_e|) / k_R m_e/|m_e| (R_d = exp([e*]x) R at rest). NaN when no rest exists:
  /// |m_e| >= M_R, or k_R = 0 with m_e != 0. The tilt task balances m_e perpendicular to its axis
  /// only; the roll part of m_e must vanish at rest (the roll is free), which the caller checks.
  Vec3 rotational_equilibrium(const Vec3& m_e) const {
    const Scalar b = m_e.norm();
    if (!(b > Scalar(0))) {
      return Vec3::Zero();
    }
    if (!(b < s_R_.bound()) || !(rot_.K_R > 0)) {
      return Vec3::Constant(std::numeric_limits<Scalar>::quiet_NaN());
    }
    return (s_R_.inverse(b) / rot_.K_R / b) * m_e;
  }
  TaskVector proportional_action(const TaskVector& xbar) const {
    return position_.proportional_action(xbar);
  }
  StaticAccuracy<Scalar, M> static_accuracy(const JointVector& q) const {
    return position_.static_accuracy(q);
  }
  /// The sampled-loop check at the position gains' loop_period: the position part's findings (K_D,
  /// the null-space damping), then k_W alone and every damping together (the constructor rejects
  /// an unstable one). For set-up and analysis (it allocates), not the real-time path.
  SampledLoopReport<Scalar, N> sampled_loop() const {
    SampledLoopReport<Scalar, N> r = position_.sampled_loop();
    if (!(r.period > 0) || !(rot_.K_W > 0)) {
      return r;
    }
    SampledLoopSettings<Scalar, N> settings;
    if (position_.gains().posture_stiffness > 0) {
      settings.configurations.push_back(position_.gains().posture);
    }
    const auto qs = sampled_configurations(model(), settings);
    int axis = 0;
    r.findings.push_back(sampled_finding(RotationalPart{*this}, "K_W", r.period, qs, axis));
    r.findings.back().value = rot_.K_W;
    r.findings.push_back(sampled_finding(*this, "every damping together", r.period, qs, axis));
    return r;
  }

  template <class Row>
  void record(const Output& out, const State& s, Row& row) const {
    position_.record(out, s, row);
    row.add("eo", out.e_R);
    row.add("mR", out.m_R);
  }

 private:
  // Gravity compensation within the limits (zero if even that is not finite).
  Output safe(const typename Model::Workspace& ws, ControlStatus status) const noexcept {
    Output out;
    const JointVector g = position_.model().gravity(ws);
    out.u = detail::all_finite(g) ? clip(g) : JointVector::Zero();
    out.status = status;
    return out;
  }

  // m = sigma_R(k_R |e|) e/|e| - sigma_W(k_W |w|) w/|w|: |m| <= M_R + M_W.
  Vec3 moment(const Vec3& e, const Vec3& w) const noexcept {
    Vec3 m = Vec3::Zero();
    const Scalar a = e.norm(), b = w.norm();
    if (a > Scalar(0)) {
      m += (s_R_(rot_.K_R * a) / a) * e;
    }
    if (b > Scalar(0)) {
      m -= (s_W_(rot_.K_W * b) / b) * w;
    }
    return m;
  }

  JointVector clip(const JointVector& u) const noexcept { return u.cwiseMax(-T_).cwiseMin(T_); }

  // e and m of the rotational part at this reading: the one place the law computes them.
  void rotational(const typename Model::Workspace& ws, const Matrix<Scalar, 3, N>& Jw,
                  const JointVector& qd, const Eigen::Quaternion<Scalar>& q_d, Vec3& e,
                  Vec3& m) const noexcept {
    const Mat3 R = position_.model().orientation(ws);
    Vec3 w = Jw * qd;
    if (rot_.task == RotationTask::full) {
      e = orientation_error(q_d, Eigen::Quaternion<Scalar>(R));
    } else {
      const Vec3 a = R * rot_.axis;
      e = tilt_error<Scalar>(q_d.normalized() * rot_.axis, a);
      w -= a.dot(w) * a;  // w_perp: the roll about a is not damped here
    }
    m = moment(e, w);
  }

  // The rotational part alone, J_w^T m, as sampled_finding evaluates a law (the check of k_W).
  struct RotationalPart {
    using Scalar = typename Model::Scalar;
    static constexpr int N = SaturatingPoseStiffnessController::N;
    static constexpr int M = SaturatingPoseStiffnessController::M;
    using MeasurementType = typename SaturatingPoseStiffnessController::MeasurementType;
    using Reference = typename SaturatingPoseStiffnessController::Reference;
    using State = typename SaturatingPoseStiffnessController::State;
    struct Out {
      JointVector u;
    };
    const SaturatingPoseStiffnessController& law;
    const Model& model() const { return law.model(); }
    State initial_state(const MeasurementType& /*m*/) const { return State(); }
    Out evaluate(const MeasurementType& m, const Reference& ref, const State& /*s*/) const {
      const auto ws = law.model().workspace(m.q);
      const Matrix<Scalar, 3, N> Jw = law.model().angular_jacobian(ws);
      Vec3 e, moment;
      law.rotational(ws, Jw, m.qd, ref.q_d, e, moment);
      return Out{Jw.transpose() * moment};
    }
  };

  // The position law's gains with T' (pose_position_limits).
  static typename Position::Gains reduced(const Model& model, typename Position::Gains g,
                                          const SatP& s_R, const SatD& s_W) {
    g.T = pose_position_limits<Scalar, N>(g.T, s_R.bound() + s_W.bound(), model.prismatic_joints(),
                                          "ictl::SaturatingPoseStiffnessController");
    return g;
  }

  Position position_;
  JointVector T_;
  RotationGains rot_;
  SatP s_R_;
  SatD s_W_;
};

}  // namespace ictl
