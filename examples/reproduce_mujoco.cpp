// Runs paper scenarios with MuJoCo as the plant (models/mjcf) and writes
// <out>/<scenario>_mujoco.csv per the output contract: [AI] Test 1 on the 2-DOF arm and [SS] Test 1
// on the SCARA and ROTRADI (ictl/mujoco/scenarios.hpp: the scenario's controller, gains,
// reference and contact law; the loop at MuJoCo's step, 1e-4 s, the command held over each step;
// no Coulomb friction, which MuJoCo's joints do not model).
//
//   ictl_reproduce_mujoco [--out DIR] [--mjcf DIR] [--duration T]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "ictl/io/csv.hpp"
#include "ictl/mujoco/scenarios.hpp"
#include "ictl/scenarios/runner.hpp"

namespace {

struct Options {
  std::string out = "results";
  std::string mjcf = ICTL_MJCF_DIR;
  std::optional<double> duration;
};

template <class Scenario>
void run_on_mujoco(Scenario s, const Options& o) {
  s = ictl::mujoco::as_on_mujoco(s);
  if (o.duration) {
    s.duration = *o.duration;
  }
  const std::string path = (std::filesystem::path(o.out) / (s.name + "_mujoco.csv")).string();
  ictl::CsvWriter csv(path);
  const ictl::scenarios::RunSettings exact;
  const auto sum = ictl::scenarios::summarize(
      s, [&](auto&& observe) { ictl::mujoco::run_scenario(s, o.mjcf, observe); },
      [&](const auto& loop, const auto& sample) {
        ictl::scenarios::record_row(csv.begin_row(), loop, sample, s, exact);
        csv.end_row();
      });
  if (sum.end.diverged) {
    throw std::runtime_error(sum.end.what);
  }
  csv.close();
  std::printf("%s on MuJoCo (%s): %.1f s, ", s.name.c_str(), ictl::mujoco::model_file(s),
              s.duration);
  if constexpr (std::is_same_v<Scenario, ictl::scenarios::StiffnessScenario>) {
    std::printf("peak |u| = %.4g, smallest margin to the limits %.4g", sum.peak.maxCoeff(),
                sum.margin);
  } else {
    std::printf("peak |u| = %.4g", sum.u_peak.maxCoeff());
  }
  std::printf("\n  -> %s (%zu rows)\n", path.c_str(), sum.rows);
}

}  // namespace

int main(int argc, char** argv) try {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "usage: ictl_reproduce_mujoco [--out DIR] [--mjcf DIR] [--duration T]\n";
      return 2;
    }
    if (a == "--out") {
      o.out = argv[++i];
    } else if (a == "--mjcf") {
      o.mjcf = argv[++i];
    } else if (a == "--duration") {
      o.duration = std::strtod(argv[++i], nullptr);
    } else {
      std::cerr << "ictl_reproduce_mujoco: unknown option " << a << "\n";
      return 2;
    }
  }
  std::filesystem::create_directories(o.out);
  run_on_mujoco(ictl::scenarios::impedance_t1_lissajous(), o);
  run_on_mujoco(ictl::scenarios::stiffness_t1_scara(), o);
  run_on_mujoco(ictl::scenarios::stiffness_t1_rotradi(), o);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "ictl_reproduce_mujoco: " << e.what() << "\n";
  return 1;
}
