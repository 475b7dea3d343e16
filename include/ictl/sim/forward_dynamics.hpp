// Forward dynamics of a rigid manipulator with joint friction and a contact force:
//
//   M(q) qdd + C(q, qd) qd + g(q) + F_v qd + f_s(qd) + f_c = tau - J^T(q) f_e,
//
// with f_s the smooth part of the friction where it has one (JointFriction::with_sigmoid).
//
// Coulomb friction f_c is resolved with a Karnopp stick band: a joint whose speed is below the band
// is held (its residual speed decays with the friction's relaxation time) as long as the torque
// that holds it lies within its Coulomb levels; otherwise it slips at the Coulomb level in the
// direction it is driven. Writing sign(qd) inside a fixed-step integrator instead makes a joint
// that should stick chatter and creep at a rate set by the step.
#pragma once

#include <cmath>

#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"

namespace ictl {

/// Joint accelerations of `model` at (q, qd) under applied torque tau and contact force fe.
/// `ws` is model.workspace(q), shared with the caller's other evaluations at the same q.
template <class Model>
typename Model::JointVector forward_dynamics(const Model& model,
                                             const typename Model::Workspace& ws,
                                             const typename Model::JointVector& qd,
                                             const typename Model::JointVector& tau,
                                             const typename Model::TaskVector& fe) {
  using Scalar = typename Model::Scalar;
  using JointVector = typename Model::JointVector;
  using JointMatrix = typename Model::JointMatrix;
  constexpr int n = Model::kDof;

  const auto& friction = model.friction();
  const JointMatrix M = model.inertia(ws);
  const JointVector b = tau - model.coriolis(ws, qd) - model.gravity(ws) -
                        model.jacobian(ws).transpose() * fe - friction.viscous().cwiseProduct(qd) -
                        friction.smooth_torque(qd);

  if (!friction.has_coulomb()) {
    return linalg::solve_symmetric(M, b);
  }

  // f: Coulomb torque of the slipping joints; stuck(i): joint i held by static friction.
  JointVector f = JointVector::Zero();
  Eigen::Matrix<bool, n, 1> stuck;
  for (int i = 0; i < n; ++i) {
    stuck(i) = friction.has_coulomb(i) && std::abs(qd(i)) < friction.stick_velocity();
    if (!stuck(i)) {
      f(i) = friction.coulomb(i, qd(i));
    }
  }

  JointVector qdd = JointVector::Zero();
  // Each pass frees at least one joint or stops, so n + 1 passes suffice.
  for (int pass = 0; pass <= n; ++pass) {
    JointMatrix A;
    JointVector r;
    for (int i = 0; i < n; ++i) {
      if (stuck(i)) {
        A.row(i).setZero();
        A(i, i) = Scalar(1);
        r(i) = -qd(i) / friction.relaxation_time();
      } else {
        A.row(i) = M.row(i);
        r(i) = b(i) - f(i);
      }
    }
    qdd = linalg::solve(A, r);

    bool released = false;
    for (int i = 0; i < n; ++i) {
      if (!stuck(i)) {
        continue;
      }
      const Scalar holding = b(i) - M.row(i).dot(qdd);  // friction needed to hold joint i
      const Scalar capacity =
          holding > 0 ? friction.coulomb_positive()(i) : friction.coulomb_negative()(i);
      if (std::abs(holding) > capacity) {
        stuck(i) = false;
        f(i) = friction.coulomb(i, holding);
        released = true;
      }
    }
    if (!released) {
      break;
    }
  }
  return qdd;
}

}  // namespace ictl
