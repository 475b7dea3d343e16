// The environment of an arm chosen at run time: free space or a plane (PlaneSurface), behind one
// type, so that a program (or the Python module) offering both builds one closed loop.
#pragma once

#include <optional>

#include "ictl/environment/plane.hpp"

namespace ictl {

template <typename Scalar, int M = 3>
class SpaceEnvironment {
 public:
  using TaskVector = Vector<Scalar, M>;
  using Plane = PlaneSurface<Scalar, M>;

  /// Free space.
  SpaceEnvironment() = default;
  /// The plane p.
  SpaceEnvironment(const Plane& p) : plane_(p) {}  // NOLINT(google-explicit-constructor)

  bool free() const { return !plane_; }
  const std::optional<Plane>& plane() const { return plane_; }

  TaskVector force(const TaskVector& x, const TaskVector& xd) const {
    return plane_ ? plane_->force(x, xd) : TaskVector::Zero();
  }
  Scalar potential(const TaskVector& x) const { return plane_ ? plane_->potential(x) : Scalar(0); }
  Matrix<Scalar, M, M> force_gradient(const TaskVector& x) const {
    return plane_ ? plane_->force_gradient(x) : Matrix<Scalar, M, M>::Zero();
  }

 private:
  std::optional<Plane> plane_;
};

}  // namespace ictl
