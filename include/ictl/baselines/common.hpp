// What the baseline controllers share (docs/comparison.md): the peers' orientation errors, the
// damped pseudo-inverse null-space projector of Franka's examples, the per-tick torque-rate clamp,
// and the state every baseline keeps, the last command it sent. Each baseline is a controller of
// the library's concept (validated gains, ictl::step through tick(), no allocation), written from
// its source's formulas; unlike the library's laws it bounds nothing itself beyond what its source
// does, which is the point of comparing with it.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl::baselines {

/// Franka's orientation error (franka_ros cartesian_impedance_example_controller.cpp, update()):
/// the measured quaternion q flipped when q_d . q < 0, q_e = q^-1 q_d, and e_o = -R vec(q_e), R
/// the measured rotation; the law's error is [p - p_d; e_o]. |e_o| = sin(theta / 2) for an error
/// of theta: half the rotation vector for small errors, at most 1 for any.
template <typename Scalar>
Vector<Scalar, 3> franka_orientation_error(const Eigen::Quaternion<Scalar>& q_d,
                                           const Matrix<Scalar, 3, 3>& R) noexcept {
  Eigen::Quaternion<Scalar> q(R);
  if (q_d.coeffs().dot(q.coeffs()) < Scalar(0)) {
    q.coeffs() = -q.coeffs();
  }
  const Eigen::Quaternion<Scalar> q_e = q.inverse() * q_d.normalized();
  return -(R * q_e.vec());
}

/// robosuite's orientation error (robosuite/utils/control_utils.py, orientation_error(desired,
/// current)): 0.5 sum_i r_i x r_d,i over the columns of R and R_d, which is sin(theta) n for
/// R_d = exp(theta [n]x) R (the rotation vector to first order; the docstring calls it the
/// axis-angle). The law's error is desired minus current: it pushes along +e.
template <typename Scalar>
Vector<Scalar, 3> robosuite_orientation_error(const Matrix<Scalar, 3, 3>& R_d,
                                              const Matrix<Scalar, 3, 3>& R) noexcept {
  Vector<Scalar, 3> e = Vector<Scalar, 3>::Zero();
  for (int i = 0; i < 3; ++i) {
    e += R.col(i).cross(R_d.col(i));
  }
  return Scalar(0.5) * e;
}

/// Franka's null-space projector I - J^T J^T#, with J^T# = V S (S^2 + lambda^2 I)^-1 U^T the
/// damped pseudo-inverse of J^T = U S V^T (franka_example_controllers pseudo_inversion.h), which
/// equals (J J^T + lambda^2 I)^-1 J: one symmetric 6 x 6 solve, no SVD.
template <typename Scalar, int N>
Matrix<Scalar, N, N> damped_null_projector(const Matrix<Scalar, 6, N>& J, Scalar lambda) noexcept {
  const Matrix<Scalar, 6, 6> A =
      J * J.transpose() + lambda * lambda * Matrix<Scalar, 6, 6>::Identity();
  const Matrix<Scalar, 6, N> JTpinv = linalg::solve_symmetric(A, J);
  return Matrix<Scalar, N, N>::Identity() - J.transpose() * JTpinv;
}

/// u moved at most `step` (per joint) from `last`: franka_ros's saturateTorqueRate, libfranka's
/// limitRate over one tick, CRISP's rate clamp.
template <typename Scalar, int N>
Vector<Scalar, N> clamp_step(const Vector<Scalar, N>& u, const Vector<Scalar, N>& last,
                             const Vector<Scalar, N>& step) noexcept {
  return ictl::detail::step_towards(u, last, step);
}

/// What a clamped baseline sends: its law's command moved at most `step` per joint from the last
/// one (clamp_step), then clipped to +-T (infinite T: no clip).
template <typename Scalar, int N>
Vector<Scalar, N> clamp_and_clip(const Vector<Scalar, N>& u, const Vector<Scalar, N>& last,
                                 Scalar step, const Vector<Scalar, N>& T) noexcept {
  return clamp_step<Scalar, N>(u, last, Vector<Scalar, N>::Constant(step)).cwiseMax(-T).cwiseMin(T);
}

/// evaluate() of a baseline that ticks: a tick of its nominal period on a copy of the state.
template <class Baseline>
typename Baseline::Output tick_on_copy(const Baseline& b,
                                       const typename Baseline::MeasurementType& m,
                                       const typename Baseline::Reference& ref,
                                       typename Baseline::State s,
                                       typename Baseline::Scalar period) noexcept {
  return b.tick(m, ref, s, period);
}

/// The geometric Jacobian [J_v; J_w] of a chain's tool point.
template <class Model>
Matrix<typename Model::Scalar, 6, Model::kDof> pose_jacobian(
    const Model& model, const typename Model::Workspace& ws) noexcept {
  Matrix<typename Model::Scalar, 6, Model::kDof> J;
  J.template topRows<3>() = model.jacobian(ws);
  J.template bottomRows<3>() = model.angular_jacobian(ws);
  return J;
}

/// The command of a baseline's tick, before and after its own clip or clamp.
template <typename Scalar, int N, int S>
struct BaselineOutput {
  Vector<Scalar, N> u = Vector<Scalar, N>::Zero();      ///< the command sent
  Vector<Scalar, N> u_law = Vector<Scalar, N>::Zero();  ///< the law's, before any clip or clamp
  Vector<Scalar, S> state_dot = Vector<Scalar, S>::Zero();
  Vector<Scalar, 6> e = Vector<Scalar, 6>::Zero();  ///< the pose error the law acts on
  ControlStatus status = ControlStatus::ok;
};

namespace detail {

/// Per-axis gains given as a 6-vector [translation; rotation]: finite and >= 0.
template <typename Scalar, int K>
void require_gains(const char* where, const char* name, const Vector<Scalar, K>& v) {
  ictl::detail::require_all_finite(where, name, v);
  for (int i = 0; i < K; ++i) {
    if (!(v(i) >= Scalar(0))) {
      ictl::detail::fail(where, ": ", name, "[", i + 1, "] = ", v(i), " must be >= 0");
    }
  }
}

/// A per-tick step bound: > 0, or +infinity for "no clamp".
template <typename Scalar>
void require_step(const char* where, const char* name, Scalar v) {
  if (!(v > Scalar(0))) {
    ictl::detail::fail(where, ": ", name, " = ", v, " must be > 0 (infinity: no clamp)");
  }
}

/// The tick's outcome when the law's command is not finite: the last command held (a robot would
/// refuse the value), status non_finite.
template <class Out, class Vec>
void hold_last(Out& out, const Vec& last) noexcept {
  out.u = ictl::detail::all_finite(last) ? last : Vec::Zero();
  out.status = ControlStatus::non_finite;
}

}  // namespace detail
}  // namespace ictl::baselines
