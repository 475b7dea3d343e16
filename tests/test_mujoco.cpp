// The MuJoCo models shipped in models/mjcf equal the closed-form models, and paper runs on MuJoCo
// agree with the built-in plant. Built only when MuJoCo is found.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "ictl/ictl.hpp"
#include "ictl/mujoco/plant.hpp"
#include "peers/arm_bodies.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Arm = ictl::TwoLinkArm<double>;

std::string mjcf(const char* name) { return std::string(ICTL_MJCF_DIR) + "/" + name; }

Eigen::Matrix<double, 2, 3> xz() {
  Eigen::Matrix<double, 2, 3> P;
  P << 1, 0, 0, 0, 0, 1;
  return P;
}

template <int N, class Closed>
void expect_same_dynamics(const ictl::mujoco::Plant<N, N == 2 ? 2 : 3>& plant, Closed&& closed,
                          unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int k = 0; k < 300; ++k) {
    Eigen::Matrix<double, N, 1> q, qd;
    for (int i = 0; i < N; ++i) {
      q(i) = u(gen);
      qd(i) = u(gen);
    }
    plant.set_state(q, qd);
    Eigen::Matrix<double, N, N> M, Mc;
    Eigen::Matrix<double, N, 1> bias, bc;
    plant.dynamics(M, bias);
    closed(q, qd, Mc, bc);
    EXPECT_LT((M - Mc).norm(), 1e-9 * (1 + Mc.norm())) << "M at q = " << q.transpose();
    EXPECT_LT((bias - bc).norm(), 1e-9 * (1 + bc.norm())) << "C qd + g at q = " << q.transpose();
  }
}

TEST(MuJoCo, TwoLinkArmModelIsTheClosedForm) {
  const auto model = ictl::mujoco::Model::from_file(mjcf("two_link_arm.xml"));
  const ictl::mujoco::Plant<2, 2> plant(model, "end_effector", xz());
  const Arm::DynParams theta = ictl_bench::ArmBodies().theta_d();
  expect_same_dynamics<2>(
      plant,
      [&](const Vec2& q, const Vec2& qd, Eigen::Matrix2d& M, Vec2& b) {
        const auto t = Arm::workspace(q);
        M = Arm::inertia(t, theta);
        b = Arm::coriolis(t, qd, theta) + Arm::gravity(t, theta);
      },
      1);
  // The site is the end effector of (1), with the task frame (x, z).
  plant.set_state(Vec2(0.3, 1.2), Vec2::Zero());
  Vec2 x;
  Eigen::Matrix2d J;
  plant.kinematics(x, J);
  const auto t = Arm::workspace(Vec2(0.3, 1.2));
  EXPECT_LT((x - Arm::position(t, Arm::table1_kinematics())).norm(), 1e-12);
  EXPECT_LT((J - Arm::jacobian(t, Arm::table1_kinematics())).norm(), 1e-12);
}

TEST(MuJoCo, ScaraModelReproducesThePrintedDynamics) {
  const auto model = ictl::mujoco::Model::from_file(mjcf("scara.xml"));
  const ictl::mujoco::Plant<3, 3> plant(model, "end_effector", Eigen::Matrix3d::Identity());
  const ictl::Scara<> s;
  expect_same_dynamics<3>(
      plant,
      [&](const Vec3& q, const Vec3& qd, Eigen::Matrix3d& M, Vec3& b) {
        const auto t = s.workspace(q);
        M = s.inertia(t);
        b = s.coriolis(t, qd) + s.gravity(t);
      },
      2);
  plant.set_state(Vec3(111.08 * M_PI / 180, -110.46 * M_PI / 180, 0.56), Vec3::Zero());
  Vec3 x;
  Eigen::Matrix3d J;
  plant.kinematics(x, J);
  EXPECT_LT((x - Vec3(0.2881, 0.4248, -0.4108)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(MuJoCo, RotradiModelIsTheReconstruction) {
  const auto model = ictl::mujoco::Model::from_file(mjcf("rotradi.xml"));
  const ictl::mujoco::Plant<3, 3> plant(model, "end_effector", Eigen::Matrix3d::Identity());
  const ictl::Rotradi<> r;
  expect_same_dynamics<3>(
      plant,
      [&](const Vec3& q, const Vec3& qd, Eigen::Matrix3d& M, Vec3& b) {
        const auto t = r.workspace(q);
        M = r.inertia(t);
        b = r.coriolis(t, qd) + r.gravity(t);
      },
      3);
  plant.set_state(Vec3(-5, 95, -95) * M_PI / 180, Vec3::Zero());
  Vec3 x;
  Eigen::Matrix3d J;
  plant.kinematics(x, J);
  const auto t = r.workspace(Vec3(-5, 95, -95) * M_PI / 180);
  EXPECT_LT((x - r.position(t)).norm(), 1e-12);
  EXPECT_LT((J - r.jacobian(t)).norm(), 1e-12);
}

// A paper run on MuJoCo and on the built-in plant, both as a loop at MuJoCo's period (1e-4 s) with
// the command held over it (simulate_sampled with one RK4 step per period), same controller.
// Returns the largest joint-position difference over the 1 ms samples.
template <class Scenario>
double compare_runs(const Scenario& s, const char* file,
                    const Eigen::Matrix<double, Scenario::kTaskDim, 3>& P, double period = 1e-4) {
  std::vector<Eigen::VectorXd> builtin, mj;
  ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    constexpr int N = Loop::N;
    ictl::SampledSettings set;
    set.period = period;
    set.substeps = 1;
    set.duration = s.duration;
    ictl::simulate_sampled(loop, X0, set,
                           [&](const auto& sample) { builtin.push_back(sample.measurement.q); });
    const auto model = ictl::mujoco::Model::from_file(mjcf(file));
    model.model()->opt.timestep = period;
    const ictl::mujoco::Plant<N, Loop::M> plant(model, "end_effector", P);
    plant.set_state(X0.template head<N>(), X0.template segment<N>(N));
    ictl::mujoco::RunSettings rs;
    rs.duration = s.duration;
    ictl::mujoco::run(plant, loop.controller(), loop.environment(), loop.trajectory(),
                      loop.options().torque_limit, rs,
                      [&](const auto& sample) { mj.push_back(sample.measurement.q); });
  });
  EXPECT_EQ(builtin.size(), mj.size());
  double d = 0;
  for (std::size_t k = 0; k < std::min(builtin.size(), mj.size()); ++k) {
    d = std::max(d, (builtin[k] - mj[k]).norm());
  }
  return d;
}

struct ImpedanceCase : ictl::scenarios::ImpedanceScenario {
  static constexpr int kTaskDim = 2;
};
struct StiffnessCase : ictl::scenarios::StiffnessScenario {
  static constexpr int kTaskDim = 3;
};

TEST(MuJoCo, FreeMotionRunAgreesWithTheBuiltInPlant) {
  // [AI] Test 1 with the plant's viscous friction (MuJoCo: joint damping) and no Coulomb part
  // (MuJoCo's frictionloss is a different model). Same arm, same RK4 step, same held torque: the
  // runs agree to round-off. Measured: 7.7e-16 rad over 2 s.
  ImpedanceCase s;
  static_cast<ictl::scenarios::ImpedanceScenario&>(s) = ictl::scenarios::impedance_t1_lissajous();
  s.coulomb_friction = false;
  s.plant_dynamics = ictl_bench::ArmBodies().theta_d();  // the bodies of the MJCF model
  s.duration = 2.0;
  const double d = compare_runs(s, "two_link_arm.xml", xz());
  std::printf("[AI] Test 1, MuJoCo against the built-in plant: max |dq| = %.3g rad\n", d);
  EXPECT_LT(d, 1e-8);
}

TEST(MuJoCo, ContactRunAgreesWithTheBuiltInPlant) {
  // [SS] Test 1 on the SCARA, viscous friction only, contact with the surface of the library.
  // MuJoCo holds the contact force over each 0.1 ms step (it is evaluated once, at the tick), the
  // built-in RK4 evaluates it at every stage: an O(h) difference against a 10000 N/m surface.
  // Measured over 2 s: 1.28e-4 (rad or m) at h = 1e-4 s and 6.4e-5 at 5e-5 s, i.e. first order in h
  // as explained.
  StiffnessCase s;
  static_cast<ictl::scenarios::StiffnessScenario&>(s) = ictl::scenarios::stiffness_t1_scara();
  s.coulomb_friction = false;
  s.duration = 2.0;
  const double d = compare_runs(s, "scara.xml", Eigen::Matrix3d::Identity());
  const double d2 = compare_runs(s, "scara.xml", Eigen::Matrix3d::Identity(), 5e-5);
  std::printf(
      "[SS] Test 1 SCARA, MuJoCo against the built-in plant: max |dq| = %.3g (%.3g at half the "
      "step)\n",
      d, d2);
  EXPECT_LT(d, 2e-4);
  EXPECT_LT(d2, 0.6 * d);  // halves with the step: the held contact force, nothing else
}

TEST(MuJoCo, TheSensorModelSitsBetweenPlantAndController) {
  // Zero settings: the run equals the exact one bit for bit; with noise the controller reads
  // corrupted values while the samples keep the plant's true state.
  auto s = ictl::scenarios::stiffness_t1_scara();
  s.coulomb_friction = false;
  s.duration = 0.3;
  auto run = [&](const auto& sensor) {
    std::vector<Eigen::VectorXd> out;
    ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
      const auto model = ictl::mujoco::Model::from_file(mjcf("scara.xml"));
      const ictl::mujoco::Plant<3, 3> plant(model, "end_effector", Eigen::Matrix3d::Identity());
      plant.set_state(X0.template head<3>(), X0.template segment<3>(3));
      ictl::mujoco::RunSettings rs;
      rs.duration = s.duration;
      ictl::mujoco::run(plant, loop.controller(), loop.environment(), loop.trajectory(),
                        loop.options().torque_limit, rs, sensor, [&](const auto& k) {
                          Eigen::VectorXd v(12);
                          v << k.output.u, k.measurement.q, k.measured.q, k.measured.fe;
                          out.push_back(v);
                        });
    });
    return out;
  };
  const auto exact = run(ictl::ExactMeasurement<double, 3, 3>());
  EXPECT_EQ(exact, run(ictl::SensorModel<double, 3, 3>(ictl::SensorSettings<double, 3, 3>())));
  ictl::SensorSettings<double, 3, 3> noisy;
  noisy.q_noise.setConstant(1e-3);
  const auto n = run(ictl::SensorModel<double, 3, 3>(noisy));
  ASSERT_EQ(n.size(), exact.size());
  EXPECT_EQ(n.front().segment<3>(3), exact.front().segment<3>(3));  // the plant's q at t = 0
  EXPECT_GT((n.front().segment<3>(6) - n.front().segment<3>(3)).norm(), 1e-5);  // what was read
}

}  // namespace
