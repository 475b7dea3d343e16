// Physical link data of the 2-DOF arm of [AI] for the peers that need bodies (KDL, MuJoCo): the
// data that give Table 1's theta_d1, theta_d3, theta_d4, theta_d5 exactly and theta_d2 = 0.083716
// (../docs/reproduction.md; source: the robot data notes of the project, section 1).
#pragma once

#include "ictl/models/two_link_arm.hpp"

namespace ictl_bench {

struct ArmBodies {
  double m1 = 23.902, m2 = 3.880, l1 = 0.45, l2 = 0.45;
  double lc1 = 0.0909965, lc2 = 0.0479471, I1 = 1.265383, I2 = 0.0930802, g = 9.81;

  /// theta_d of [AI] Section 5 for these bodies.
  ictl::TwoLinkArm<double>::DynParams theta_d() const {
    return ictl::TwoLinkArm<double>::dynamics_from_bodies(m1, m2, l1, lc1, lc2, I1, I2, g);
  }
};

}  // namespace ictl_bench
