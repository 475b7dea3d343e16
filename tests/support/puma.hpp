// The PUMA 560 of models/urdf as the proofs' plant: without its joints' viscous friction, which
// only removes energy and would hide a mutant's added energy in the V tests. The including test
// defines ICTL_MODEL_DIR (tests/CMakeLists.txt).
#pragma once

#include <string>

#include "ictl/models/chain/description.hpp"
#include "ictl/urdf/load.hpp"

namespace ictl_support {

inline ictl::ChainDescription puma_without_viscous_friction() {
  auto d = ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/puma560.urdf", "base_link",
                                  "tool0");
  for (auto& j : d.joints) {
    j.viscous = 0;
  }
  return d;
}

}  // namespace ictl_support
