// What a pose law reads and tracks: the position task's measurement and reference, each with its
// rotational half (docs/equations.md, "Orientation error"). Derived from the position types, so a
// pose reading or reference passes wherever a position one is expected.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Geometry>

#include "ictl/core/rotation.hpp"
#include "ictl/core/types.hpp"

namespace ictl {

/// The desired pose at one instant: the tool point's x_d, xd_d, xdd_d, and the tool frame's
/// orientation q_d (a unit quaternion, base frame), angular velocity w_d and acceleration wd_d
/// (base frame). The default orientation is the identity.
template <typename Scalar>
struct PoseReference : TaskReference<Scalar, 3> {
  Eigen::Quaternion<Scalar> q_d = Eigen::Quaternion<Scalar>::Identity();
  Vector<Scalar, 3> w_d = Vector<Scalar, 3>::Zero();
  Vector<Scalar, 3> wd_d = Vector<Scalar, 3>::Zero();
};

/// A pose law's reading: the position task's, plus the moment m_e the tool exerts on the
/// environment about the tool point (base frame; zero for a contact at the tool point).
template <typename Scalar, int N>
struct PoseMeasurement : Measurement<Scalar, N, 3> {
  Vector<Scalar, 3> me = Vector<Scalar, 3>::Zero();
};

namespace detail {

/// A pose law's reference: one with an orientation target q_d.
template <class R, class = void>
struct is_pose_reference : std::false_type {};
template <class R>
struct is_pose_reference<R, std::void_t<decltype(std::declval<const R&>().q_d)>> : std::true_type {
};

/// A reference orientation the real-time path accepts: finite, of norm within 10 % of 1 (it is
/// normalised before use; anything farther is a corrupted reference, not a rounding error).
template <typename Scalar>
bool valid_orientation(const Eigen::Quaternion<Scalar>& q) noexcept {
  const Scalar n = q.coeffs().norm();
  return n >= Scalar(0.9) && n <= Scalar(1.1);  // false for NaN
}

}  // namespace detail

/// A position trajectory with a constant orientation held: at(t) is the trajectory's x_d(t) and
/// its derivatives, with q_d fixed and w_d = wd_d = 0 (a tool held perpendicular to a surface
/// while it moves).
template <typename Scalar, class Trajectory>
class HeldOrientation {
 public:
  /// \param position the tool point's trajectory (at(t) gives a TaskReference<Scalar, 3>)
  /// \param q_d      the orientation held (normalised here)
  HeldOrientation(const Trajectory& position, const Eigen::Quaternion<Scalar>& q_d)
      : position_(position), q_d_(q_d.normalized()) {}
  PoseReference<Scalar> at(Scalar t) const {
    PoseReference<Scalar> r;
    static_cast<TaskReference<Scalar, 3>&>(r) = position_.at(t);
    r.q_d = q_d_;
    return r;
  }
  const Trajectory& position() const { return position_; }
  const Eigen::Quaternion<Scalar>& orientation() const { return q_d_; }

 private:
  Trajectory position_;
  Eigen::Quaternion<Scalar> q_d_;
};

}  // namespace ictl
