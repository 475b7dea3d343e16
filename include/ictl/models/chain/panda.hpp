// Published data of the Franka Emika Panda that its URDF and MJCF files cannot carry: the joint
// friction identified by C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano and A. De Luca,
// "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters
// Using Penalty-Based Optimization", IEEE RA-L 4(4):4147-4154, 2019, Supplementary Material,
// Table I; and the torque and torque-rate limits of Franka's documentation
// (control_parameters.rst). The arm itself is models/urdf/panda.urdf and models/mjcf/panda.xml.
#pragma once

#include "ictl/core/types.hpp"
#include "ictl/models/friction.hpp"

namespace ictl::chains {

/// tau_f,i(qd) = phi1 / (1 + exp(-phi2 (qd + phi3))) - phi1 / (1 + exp(-phi2 phi3)), per joint, as
/// a plant friction (no viscous or Coulomb part: the model has none).
inline JointFriction<double, 7> panda_friction() {
  Vector<double, 7> phi1, phi2, phi3;
  phi1 << 5.4615e-1, 0.87224, 6.4068e-1, 1.2794, 8.3904e-1, 3.0301e-1, 5.6489e-1;
  phi2 << 5.1181, 9.0657, 1.0136e1, 5.5903, 8.3469, 1.7133e1, 1.0336e1;
  phi3 << 3.9533e-2, 2.5882e-2, -4.6070e-2, 3.6194e-2, 2.6226e-2, -2.1047e-2, 3.5526e-3;
  return JointFriction<double, 7>().with_sigmoid(phi1, phi2, phi3);
}

/// The Panda's torque limits tau_max [N m] (Franka's documentation).
inline Vector<double, 7> panda_torque_limits() {
  Vector<double, 7> T;
  T << 87, 87, 87, 87, 12, 12, 12;
  return T;
}

/// The Panda's torque-rate limit dtau_max [N m/s], the same on every joint; exceeding it aborts the
/// robot's motion.
inline Vector<double, 7> panda_torque_rate_limits() { return Vector<double, 7>::Constant(1000.0); }

}  // namespace ictl::chains
