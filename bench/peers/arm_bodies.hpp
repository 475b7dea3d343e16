// Physical link data of the 2-DOF arm of [AI] for the peers that need bodies (KDL, MuJoCo).
#pragma once

#include "ictl/models/two_link_arm.hpp"

namespace ictl_bench {

using ArmBodies = ictl::TwoLinkArm<double>::Bodies;

}  // namespace ictl_bench
