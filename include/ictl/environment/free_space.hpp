// No environment: the end effector never touches anything.
#pragma once

#include "ictl/core/types.hpp"

namespace ictl {

template <typename Scalar, int M>
struct FreeSpace {
  using TaskVector = Vector<Scalar, M>;

  /// Force the end effector exerts on the environment.
  TaskVector force(const TaskVector& /*x*/, const TaskVector& /*xd*/) const {
    return TaskVector::Zero();
  }
  /// Elastic energy stored in the contact.
  Scalar potential(const TaskVector& /*x*/) const { return Scalar(0); }
  /// d f_e / dx (the stiffness law's equilibrium and V take it): zero.
  Matrix<Scalar, M, M> force_gradient(const TaskVector& /*x*/) const {
    return Matrix<Scalar, M, M>::Zero();
  }
};

}  // namespace ictl
