// The adaptive impedance controller inside a user's own 1 kHz loop. The "robot" here is the
// library's simulated 2-DOF arm, standing in for the user's drivers; everything between
// read_sensors() and send_torque() is what a real loop looks like.
#include <cstdio>
#include <exception>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/fixed_period.hpp"
#include "ictl/models/two_link_arm.hpp"
#include "ictl/sim/forward_dynamics.hpp"
#include "ictl/sim/rk4.hpp"
#include "ictl/trajectories/planar.hpp"

namespace {

using Arm = ictl::TwoLinkArm<double>;
using Law = ictl::AdaptiveImpedanceController<Arm>;

// Stand-in hardware: the arm of [AI] with its friction, advanced by RK4 between ticks.
struct SimulatedRobot {
  Arm arm;
  Eigen::Vector4d s = (Eigen::Vector4d() << 0.0, M_PI / 2, 0.0, 0.0).finished();  // q, qd
  Law::MeasurementType read_sensors() const {
    Law::MeasurementType m;
    m.q = s.head<2>();
    m.qd = s.tail<2>();
    m.x = arm.position(Arm::workspace(m.q));
    return m;  // m.fe = 0: free motion
  }
  void send_torque(const Arm::JointVector& tau, double dt) {
    auto f = [&](double, const Eigen::Vector4d& x) {
      Eigen::Vector4d d;
      d << x.tail<2>(), ictl::forward_dynamics(arm, Arm::workspace(x.head<2>()), x.tail<2>(), tau,
                                               Arm::TaskVector::Zero());
      return d;
    };
    s = ictl::rk4_step(f, 0.0, s, dt);
  }
};

}  // namespace

int main() try {
  // --- the user's loop (this part is shown in the README) ---------------------------------------
  // clang-format off
  Law::Gains g;  // [AI] Test 1, with Gamma_d / 10: the paper's value needs a loop of >= 5 kHz
  g.M_d << 2, 2;  g.B_d << 50, 50;  g.K_d << 150, 150;  g.K_D << 2000, 2000;
  g.Gamma_d << 200, 0.0007, 0.08, 20, 0.15;  g.Gamma_k << 1.2, 1.2;  g.Lambda_k << 50, 50;
  g.lambda = 10;  g.lambda_a = 1.0 / 60;
  Law::Options o;  o.torque_limit << 150, 15;  // the actuators' limits: |u_i| <= T_i always
  // clang-format on
  const Law law(Arm(), ictl::PdPotential<double, 2>({15000, 15000}), g,
                (Arm::DynParams() << 2.0, 0.15, 0.15, 30.0, 1.0).finished(), {0.5, 0.6}, o);
  const ictl::LissajousPath<double> path({0.35, -0.4}, 0.25, 3.0, 2.0);

  SimulatedRobot robot;
  const double dt = 1e-3;  // 1 kHz
  Law::State state = law.initial_state(robot.read_sensors());
  for (int k = 0; k <= 10000; ++k) {  // 10 s
    const Law::MeasurementType m = robot.read_sensors();
    const auto out = ictl::step(law, m, path.at(k * dt), state, dt);  // noexcept, no allocation
    if (out.status != ictl::ControlStatus::ok) {
      // u is a safe fallback; a real loop would also hold position and raise an alarm
    }
    robot.send_torque(out.u, dt);
    if (k % 2000 == 0) {
      std::printf("t = %4.1f s  |xi~| = %.2e m  theta_k^ = (%.4f, %.4f)\n", k * dt, out.xi.norm(),
                  state.theta_k_hat()(0), state.theta_k_hat()(1));
    }
  }
  return 0;
} catch (const std::exception& e) {  // gains rejected at construction
  std::fprintf(stderr, "ictl_user_loop: %s\n", e.what());
  return 1;
}
