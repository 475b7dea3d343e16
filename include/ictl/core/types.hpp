// Fixed-size vocabulary shared by models, controllers, environments and the simulator.
#pragma once

#include <Eigen/Core>

namespace ictl {

template <typename Scalar, int Rows>
using Vector = Eigen::Matrix<Scalar, Rows, 1>;

template <typename Scalar, int Rows, int Cols>
using Matrix = Eigen::Matrix<Scalar, Rows, Cols>;

/// What a controller may read in one control tick: joint state, end-effector position and contact
/// force as measured, and (only for the idealised loop of the stability proofs) joint acceleration.
template <typename Scalar, int N, int M>
struct Measurement {
  Vector<Scalar, N> q = Vector<Scalar, N>::Zero();    ///< joint positions [rad or m]
  Vector<Scalar, N> qd = Vector<Scalar, N>::Zero();   ///< joint velocities
  Vector<Scalar, N> qdd = Vector<Scalar, N>::Zero();  ///< joint accelerations (ideal loop only)
  Vector<Scalar, M> x = Vector<Scalar, M>::Zero();    ///< end-effector position [m]
  Vector<Scalar, M> fe = Vector<Scalar, M>::Zero();   ///< force exerted on the environment [N]
};

/// Desired task-space motion at one instant: position and its first two time derivatives.
template <typename Scalar, int M>
struct TaskReference {
  Vector<Scalar, M> x = Vector<Scalar, M>::Zero();
  Vector<Scalar, M> xd = Vector<Scalar, M>::Zero();
  Vector<Scalar, M> xdd = Vector<Scalar, M>::Zero();
};

/// Outcome of one control evaluation. Anything but `ok` means the command is the safe fallback.
enum class ControlStatus { ok, singular_jacobian, non_finite };

}  // namespace ictl
