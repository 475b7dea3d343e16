// The orientation error of the pose tasks, one definition for the whole library (docs/equations.md,
// "Orientation error"): the rotation vector e, in the base frame, of the rotation that takes the
// current orientation R to the desired one R_d,
//
//   R_d = exp([e]x) R,   |e| <= pi,
//
// computed from the unit quaternion of R_d R^T taken with a non-negative scalar part, so that e
// turns the short way (an error of 181 degrees is one of 179 the other way round) and q and -q,
// the same rotation, give the same e. Free of representation singularities: no Euler angles; e is
// smooth in R away from |e| = pi, where the short way is ambiguous and either direction is
// returned. For small errors e ~ vee(R_d R^T - R R_d^T) / 2, the error of Franka's and robosuite's
// controllers to first order.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "ictl/core/types.hpp"

namespace ictl {

/// e for orientations given as quaternions (q_d desired, q current): the rotation vector of
/// q_d q^-1 taken the short way (|e| <= pi). Inputs are normalised; a non-finite or zero one gives
/// a non-finite e (a caller on the real-time path checks it).
template <typename Scalar>
Vector<Scalar, 3> orientation_error(const Eigen::Quaternion<Scalar>& q_d,
                                    const Eigen::Quaternion<Scalar>& q) noexcept {
  Eigen::Quaternion<Scalar> d = q_d.normalized() * q.normalized().conjugate();
  Scalar w = d.w();
  Vector<Scalar, 3> v = d.vec();
  if (w < Scalar(0)) {  // -d is the same rotation: the short way has w >= 0
    w = -w;
    v = -v;
  }
  const Scalar s = v.norm();  // sin(|e| / 2)
  // |e| = 2 atan2(s, w); below 1e-8 the series 2 / w (1 - s^2 / (3 w^2)) is exact in doubles.
  const Scalar scale = s > Scalar(1e-8) ? Scalar(2) * std::atan2(s, w) / s : Scalar(2) / w;
  return scale * v;
}

/// The same for rotation matrices (proper rotations).
template <typename Scalar>
Vector<Scalar, 3> orientation_error(const Matrix<Scalar, 3, 3>& R_d,
                                    const Matrix<Scalar, 3, 3>& R) noexcept {
  return orientation_error(Eigen::Quaternion<Scalar>(R_d), Eigen::Quaternion<Scalar>(R));
}

/// The tilt error of a 5-row pose task: the rotation vector of the shortest rotation taking the
/// unit axis a to a_d (base frame), e = theta (a x a_d) / |a x a_d| with theta = angle(a, a_d) in
/// [0, pi]; a rotation about a itself (the tool's roll) is no error. At theta = pi the direction
/// is ambiguous and a fixed one perpendicular to a is returned. Inputs are normalised.
template <typename Scalar>
Vector<Scalar, 3> tilt_error(const Vector<Scalar, 3>& a_d, const Vector<Scalar, 3>& a) noexcept {
  const Vector<Scalar, 3> u = a.normalized(), u_d = a_d.normalized();
  Vector<Scalar, 3> v = u.cross(u_d);  // sin(theta) n
  const Scalar s = v.norm(), c = u.dot(u_d);
  if (s > Scalar(1e-12)) {
    return (std::atan2(s, c) / s) * v;
  }
  if (c > Scalar(0)) {
    return v;  // theta = s to rounding
  }
  return Scalar(M_PI) * u.unitOrthogonal();  // antiparallel: the short way is any way
}

/// exp([e]x): the rotation of rotation vector e (Rodrigues), the inverse of orientation_error.
template <typename Scalar>
Matrix<Scalar, 3, 3> rotation_of(const Vector<Scalar, 3>& e) noexcept {
  const Scalar a = e.norm();
  if (!(a > Scalar(0))) {
    return Matrix<Scalar, 3, 3>::Identity();
  }
  return Eigen::AngleAxis<Scalar>(a, e / a).toRotationMatrix();
}

}  // namespace ictl
