// Inverse kinematics of any model: x = K(q) solved for q by damped Newton steps from a seed, on the
// model's own position and jacobian. For setting up runs and analyses, not the real-time path.
#pragma once

#include <algorithm>
#include <optional>

#include "ictl/core/linalg.hpp"
#include "ictl/core/rotation.hpp"
#include "ictl/core/types.hpp"

namespace ictl {

/// A q with |K(q) - x| <= tolerance, reached from `seed` by Levenberg-Marquardt steps
/// dq = J^T (J J^T + mu^2 I)^-1 (x - K(q)); empty when none is found within `iterations`.
/// For a redundant arm it returns the solution the steps reach, near the seed.
template <class Model>
std::optional<typename Model::JointVector> inverse_kinematics(
    const Model& model, const typename Model::TaskVector& x,
    const typename Model::JointVector& seed, typename Model::Scalar tolerance = 1e-12,
    int iterations = 200) {
  using Scalar = typename Model::Scalar;
  constexpr int M = Model::kTaskDim;
  typename Model::JointVector q = seed;
  Scalar mu2 = Scalar(1e-6);
  for (int k = 0; k < iterations; ++k) {
    const auto ws = model.workspace(q);
    const typename Model::TaskVector e = x - model.position(ws);
    if (e.norm() <= tolerance) {
      return q;
    }
    const auto J = model.jacobian(ws);
    const Matrix<Scalar, M, M> A = J * J.transpose() + mu2 * Matrix<Scalar, M, M>::Identity();
    const typename Model::JointVector next = q + J.transpose() * linalg::solve_symmetric(A, e);
    if ((x - model.position(model.workspace(next))).norm() < e.norm()) {
      q = next;
      mu2 = std::max(mu2 / Scalar(10), Scalar(1e-12));
    } else {
      mu2 *= Scalar(10);
    }
  }
  return std::nullopt;
}

/// The same for the tool frame's pose: a q with |x - K(q)| + |e(R_d, R(q))| <= tolerance, by
/// Levenberg-Marquardt steps on the 6 rows [J; J_w] from `seed` (a model with orientation(ws) and
/// angular_jacobian(ws), ictl::ChainModel); for a redundant arm the solution the steps reach, near
/// the seed (warm-start it from the last solution along a path).
template <class Model>
std::optional<typename Model::JointVector> pose_inverse_kinematics(
    const Model& model, const typename Model::TaskVector& x,
    const Eigen::Quaternion<typename Model::Scalar>& q_d, const typename Model::JointVector& seed,
    typename Model::Scalar tolerance = 1e-10, int iterations = 200) {
  using Scalar = typename Model::Scalar;
  constexpr int N = Model::kDof;
  using Vec6 = Vector<Scalar, 6>;
  auto residual = [&](const typename Model::JointVector& q) {
    const auto ws = model.workspace(q);
    Vec6 e;
    e.template head<3>() = x - model.position(ws);
    e.template tail<3>() = orientation_error(q_d, Eigen::Quaternion<Scalar>(model.orientation(ws)));
    return e;
  };
  typename Model::JointVector q = seed;
  Scalar mu2 = Scalar(1e-6);
  Vec6 e = residual(q);
  for (int k = 0; k < iterations; ++k) {
    if (e.template head<3>().norm() + e.template tail<3>().norm() <= tolerance) {
      return q;
    }
    const auto ws = model.workspace(q);
    Matrix<Scalar, 6, N> J;
    J.template topRows<3>() = model.jacobian(ws);
    J.template bottomRows<3>() = model.angular_jacobian(ws);
    const Matrix<Scalar, 6, 6> A = J * J.transpose() + mu2 * Matrix<Scalar, 6, 6>::Identity();
    const typename Model::JointVector next = q + J.transpose() * linalg::solve_symmetric(A, e);
    const Vec6 e_next = residual(next);
    if (e_next.norm() < e.norm()) {
      q = next;
      e = e_next;
      mu2 = std::max(mu2 / Scalar(10), Scalar(1e-12));
    } else {
      mu2 *= Scalar(10);
    }
  }
  return std::nullopt;
}

}  // namespace ictl
