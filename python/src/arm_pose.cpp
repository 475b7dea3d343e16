// ictl.simulate for the pose laws (SaturatingStiffness and AdaptiveImpedance built with rotation=)
// on chains of 6 and 7 joints: the orientation held while the tool point follows the reference.
#include "simulate_arm.hpp"

namespace ictl::python {

template py::tuple simulate_arm(const ChainPoseStiffness<6>&, const ArmRunArgs&);
template py::tuple simulate_arm(const ChainPoseStiffness<7>&, const ArmRunArgs&);
template py::tuple simulate_arm(const ChainAdaptivePose<6>&, const ArmRunArgs&);
template py::tuple simulate_arm(const ChainAdaptivePose<7>&, const ArmRunArgs&);

}  // namespace ictl::python
