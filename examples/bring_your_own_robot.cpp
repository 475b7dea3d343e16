// Worked example of docs/bring_your_own_robot.md: a user's own robot model, written from body data,
// driven by the library's saturating stiffness controller in the library's simulator. The robot is
// the SCARA of [SS] described by its links instead of the paper's theta_1..theta_4; the program
// checks that it behaves as ictl::Scara does and exits non-zero otherwise, so the tutorial cannot
// rot.
#include <cmath>
#include <cstdio>
#include <exception>

#include "ictl/ictl.hpp"

namespace user {

// --- Step 1: the model. Only what the controllers and the simulator call is needed. -------------
class MyScara {
 public:
  // The vocabulary every model gives.
  using Scalar = double;
  static constexpr int kDof = 3;      // joints
  static constexpr int kTaskDim = 3;  // task coordinates
  using JointVector = Eigen::Vector3d;
  using JointMatrix = Eigen::Matrix3d;
  using TaskVector = Eigen::Vector3d;
  using Friction = ictl::JointFriction<double, 3>;

  // Whatever one configuration's functions share: computed once per evaluation by workspace(q).
  struct Workspace {
    double s1, c1, s12, c12, s2, c2, q3;
  };
  static Workspace workspace(const JointVector& q) {
    return {std::sin(q(0)),
            std::cos(q(0)),
            std::sin(q(0) + q(1)),
            std::cos(q(0) + q(1)),
            std::sin(q(1)),
            std::cos(q(1)),
            q(2)};
  }

  // Body data: two horizontal links (mass, length, COM distance, inertia about the vertical through
  // the COM) and a quill of mass m3 at the tip of link 2 that slides down with q3.
  double m1 = 5.0, l1 = 0.45, lc1 = 0.2, I1 = 1.6586;
  double m2 = 2.0, l2 = 0.45, lc2 = 0.094, I2 = 0.091228;
  double m3 = 1.16, z0 = 0.1492, g = 9.81;
  Friction joint_friction{JointVector(1.158, 0.325, 0.2), JointVector(6.571, 1.008, 0.7),
                          JointVector(6.571, 1.008, 0.7)};

  // Kinematics: needed by the controller (position, jacobian) and the simulator.
  TaskVector position(const Workspace& t) const {
    return {l1 * t.c1 + l2 * t.c12, l1 * t.s1 + l2 * t.s12, z0 - t.q3};
  }
  Eigen::Matrix3d jacobian(const Workspace& t) const {
    Eigen::Matrix3d J;
    J << -l1 * t.s1 - l2 * t.s12, -l2 * t.s12, 0, l1 * t.c1 + l2 * t.c12, l2 * t.c12, 0, 0, 0, -1;
    return J;
  }

  // Dynamics: gravity for the controller's compensation; inertia, Coriolis and friction for the
  // simulator's plant (and inertia for the Lyapunov function).
  JointMatrix inertia(const Workspace& t) const {
    const double a =
        I1 + m1 * lc1 * lc1 + I2 + m2 * (l1 * l1 + lc2 * lc2) + m3 * (l1 * l1 + l2 * l2);
    const double b = l1 * (m2 * lc2 + m3 * l2);
    const double d = I2 + m2 * lc2 * lc2 + m3 * l2 * l2;
    JointMatrix M;
    M << a + 2 * b * t.c2, d + b * t.c2, 0, d + b * t.c2, d, 0, 0, 0, m3;
    return M;
  }
  JointVector coriolis(const Workspace& t, const JointVector& qd) const {  // C(q, qd) qd
    const double h = l1 * (m2 * lc2 + m3 * l2) * t.s2;
    return {-h * (2 * qd(0) + qd(1)) * qd(1), h * qd(0) * qd(0), 0};
  }
  JointVector gravity(const Workspace& /*t*/) const { return {0, 0, -g * m3}; }
  const Friction& friction() const { return joint_friction; }

  // The bounds of [SS] Properties 1-2 that the stiffness controller's design check uses.
  JointVector gravity_bound() const { return {0, 0, g * m3}; }
  JointVector jacobian_bound() const { return {l1 + l2, l2, 1}; }
};

}  // namespace user

int main() try {
  // --- Step 2: a controller for it, with the paper's gains (they need the Remark 2 opt-in). -----
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Law = ictl::SaturatingStiffnessController<user::MyScara, Sat, SatD>;
  Law::Gains gains;
  gains.K_P = Eigen::Vector3d(750, 750, 700);
  gains.K_D = Eigen::Vector3d(150, 150, 1900);
  gains.T = Eigen::Vector3d(150, 15, 130);
  gains.rule = ictl::DesignRule::remark2;
  const user::MyScara robot;
  const Law law(robot, gains, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                {SatD(3), SatD(3), SatD(32)});
  std::printf("design check: %s\n", law.design().report().c_str());

  // --- Step 3: close the loop with an environment and a reference, and simulate. -----------------
  const auto s = ictl::scenarios::stiffness_t1_scara();  // the paper's surface and set point
  using Loop = ictl::ClosedLoop<user::MyScara, Law, ictl::PlaneSurface<double, 3>,
                                ictl::SetPoint<double, 3>>;
  Loop::Options options;
  options.torque_limit = gains.T;
  const Loop loop(robot, law, ictl::PlaneSurface<double, 3>(s.plane_point, s.plane_normal, s.k_e),
                  ictl::SetPoint<double, 3>(s.desired), options);
  ictl::SimulationSettings settings;
  settings.step = s.step;
  settings.duration = s.duration;
  Eigen::Vector3d x_end = Eigen::Vector3d::Zero();
  simulate(loop, loop.initial_state(s.q0, Eigen::Vector3d::Zero()), settings,
           [&](double t, const Loop::State& X) {
             const auto sig = loop.signals(t, X);
             x_end = sig.measurement.x;
           });

  // --- The check: the same run on the library's own SCARA ends at the same point. ----------------
  Eigen::Vector3d x_lib = Eigen::Vector3d::Zero();
  ictl::scenarios::run(s, [&](const auto&, const auto& sig) { x_lib = sig.measurement.x; });
  const double gap = (x_end - x_lib).norm();
  std::printf(
      "end point: (%.5f, %.5f, %.5f) m, with ictl::Scara (%.5f, %.5f, %.5f) m, apart %.2e m\n",
      x_end(0), x_end(1), x_end(2), x_lib(0), x_lib(1), x_lib(2), gap);
  return gap < 1e-9 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bring_your_own_robot: %s\n", e.what());
  return 1;
}
