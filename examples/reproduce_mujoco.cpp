// Runs paper scenarios with MuJoCo as the plant (models/mjcf) and writes
// <out>/<scenario>_mujoco.csv per the output contract: [AI] Test 1 on the 2-DOF arm and [SS] Test 1
// on the SCARA and ROTRADI. The controller, its gains, the reference and the contact law are those
// of the scenario; the loop runs at MuJoCo's step (1e-4 s) with the command held over each step.
// MuJoCo's joints carry the viscous friction as damping; the Coulomb levels are not modelled there.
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

#include "ictl/ictl.hpp"
#include "ictl/io/analysis_columns.hpp"
#include "ictl/mujoco/plant.hpp"

namespace {

struct Options {
  std::string out = "results";
  std::string mjcf = ICTL_MJCF_DIR;
  std::optional<double> duration;
};

template <class Scenario, class AddColumns>
void run_on_mujoco(const Scenario& s, const Options& o, const char* file,
                   const Eigen::Matrix<double, Eigen::Dynamic, 3>& P, AddColumns&& add_columns) {
  const std::string path = (std::filesystem::path(o.out) / (s.name + "_mujoco.csv")).string();
  ictl::CsvWriter csv(path);
  const auto model = ictl::mujoco::Model::from_file(o.mjcf + "/" + file);
  std::size_t rows = 0;
  double peak = 0, margin = INFINITY;
  ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    constexpr int N = Loop::N;
    constexpr int M = Loop::M;
    const ictl::mujoco::Plant<N, M> plant(model, "end_effector", P.template topRows<M>());
    plant.set_state(X0.template head<N>(), X0.template segment<N>(N));
    ictl::mujoco::RunSettings rs;
    rs.duration = s.duration;
    ictl::mujoco::run(
        plant, loop.controller(), loop.environment(), loop.trajectory(),
        loop.options().torque_limit, rs, [&](const auto& sample) {
          auto& row = csv.begin_row();
          ictl::record_columns(row, sample.t, sample.measurement, sample.reference, sample.output,
                               sample.tau, loop.controller(), sample.controller_state);
          add_columns(row, loop, sample);
          csv.end_row();
          ++rows;
          for (int i = 0; i < N; ++i) {
            peak = std::max(peak, std::abs(sample.output.u(i)));
            margin =
                std::min(margin, loop.options().torque_limit(i) - std::abs(sample.output.u(i)));
          }
        });
  });
  csv.close();
  std::printf("%s on MuJoCo (%s): %.1f s, peak |u| = %.4g", s.name.c_str(), file, s.duration, peak);
  if (std::isfinite(margin)) {
    std::printf(", smallest margin to the limits %.4g", margin);
  }
  std::printf("\n  -> %s (%zu rows)\n", path.c_str(), rows);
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

  Eigen::Matrix<double, 3, 3> xz;  // the arm's plane: task (x1, x2) = world (x, z)
  xz << 1, 0, 0, 0, 0, 1, 0, 0, 0;
  auto t1 = ictl::scenarios::impedance_t1_lissajous();
  t1.coulomb_friction = false;                                       // as the MJCF model
  t1.plant_dynamics = ictl::TwoLinkArm<double>::Bodies().theta_d();  // the MJCF model's bodies
  if (o.duration) {
    t1.duration = *o.duration;
  }
  run_on_mujoco(t1, o, "two_link_arm.xml", xz, [](auto& row, const auto& loop, const auto& sample) {
    ictl::add_impedance_columns(row, loop.controller(), sample.output, sample.controller_state,
                                loop.plant().dynamic_parameters(),
                                loop.plant().kinematic_parameters());
  });

  for (auto s : {ictl::scenarios::stiffness_t1_scara(), ictl::scenarios::stiffness_t1_rotradi()}) {
    s.coulomb_friction = false;
    if (o.duration) {
      s.duration = *o.duration;
    }
    const char* file =
        s.robot == ictl::scenarios::StiffnessScenario::Robot::scara ? "scara.xml" : "rotradi.xml";
    run_on_mujoco(s, o, file, Eigen::Matrix3d::Identity(),
                  [&](auto& row, const auto& loop, const auto& sample) {
                    ictl::add_stiffness_columns(row, loop.controller(), loop.environment(),
                                                sample.measurement, sample.reference, sample.output,
                                                s.T);
                  });
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "ictl_reproduce_mujoco: " << e.what() << "\n";
  return 1;
}
