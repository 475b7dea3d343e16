// The installed ictl::urdf component: the installed Panda's chain, gravity at the ready pose.
#include <cmath>
#include <cstdio>
#include <exception>

#include <ictl/models/chain/chain.hpp>
#include <ictl/urdf/load.hpp>

int main() try {
  const ictl::ChainModel<double, 7> panda(
      ictl::urdf::load_chain(ICTL_URDF_DIR "/panda.urdf", "panda_link0", "panda_link8"));
  Eigen::Matrix<double, 7, 1> q;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  const auto g = panda.gravity(panda.workspace(q));
  std::printf("panda: g4 at the ready pose = %.4f N m\n", g(3));
  return std::abs(g(3) - 18.5736) < 1e-3 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
