// Worked example of docs/bring_your_own_robot.md for the adaptive impedance law: a user's own
// planar 2-link arm (other lengths and masses than the paper's, angles from the horizontal),
// written with the regressors the law needs, checked with ictl::check_model, then driven along a
// Lissajous curve with unknown link lengths and inertial parameters. Exits non-zero if the model
// check fails or the arm does not track, so the tutorial cannot rot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "ictl/ictl.hpp"
#include "ictl/models/check.hpp"

namespace user {

// --- Step 1: the model, linear in theta_k = (l1, l2) and theta_d = (a, b, d, g1, g2). ----------
// A vertical-plane arm, angles from the horizontal x axis, gravity along -y:
//   x = l1 cos q1 + l2 cos(q1 + q2),  y = l1 sin q1 + l2 sin(q1 + q2),
//   M = [a + 2b cos q2, d + b cos q2; d + b cos q2, d],  C qd = b sin q2 [-(2 qd1 + qd2) qd2,
//   qd1^2], g = [g1 cos q1 + g2 cos(q1 + q2), g2 cos(q1 + q2)].
class MyArm {
 public:
  using Scalar = double;
  static constexpr int kDof = 2, kTaskDim = 2, kKinParams = 2, kDynParams = 5;
  using JointVector = Eigen::Vector2d;
  using JointMatrix = Eigen::Matrix2d;
  using TaskVector = Eigen::Vector2d;
  using KinParams = Eigen::Vector2d;
  using DynParams = Eigen::Matrix<double, 5, 1>;
  using Friction = ictl::JointFriction<double, 2>;

  struct Workspace {
    double s1, c1, s2, c2, s12, c12;
  };
  static Workspace workspace(const JointVector& q) {
    return {std::sin(q(0)), std::cos(q(0)),        std::sin(q(1)),
            std::cos(q(1)), std::sin(q(0) + q(1)), std::cos(q(0) + q(1))};
  }

  // Body data: masses [kg], lengths and COM distances [m], inertias about the COM [kg m^2].
  double m1 = 4.0, m2 = 1.5, l1 = 0.35, l2 = 0.30, lc1 = 0.15, lc2 = 0.12;
  double I1 = 0.05, I2 = 0.015, g = 9.81;
  KinParams theta_k() const { return {l1, l2}; }
  DynParams theta_d() const {
    DynParams t;
    t << I1 + m1 * lc1 * lc1 + I2 + m2 * (l1 * l1 + lc2 * lc2), m2 * l1 * lc2, I2 + m2 * lc2 * lc2,
        g * (m1 * lc1 + m2 * l1), g * m2 * lc2;
    return t;
  }

  // What the adaptive law calls: every function at an explicit parameter vector.
  static Eigen::Matrix2d jacobian(const Workspace& t, const KinParams& k) {
    Eigen::Matrix2d J;
    J << -k(0) * t.s1 - k(1) * t.s12, -k(1) * t.s12, k(0) * t.c1 + k(1) * t.c12, k(1) * t.c12;
    return J;
  }
  static TaskVector jacobian_dot_qdot(const Workspace& t, const JointVector& qd,
                                      const KinParams& k) {
    const double w1 = qd(0) * qd(0), w12 = (qd(0) + qd(1)) * (qd(0) + qd(1));
    return {-k(0) * t.c1 * w1 - k(1) * t.c12 * w12, -k(0) * t.s1 * w1 - k(1) * t.s12 * w12};
  }
  static JointMatrix inertia(const Workspace& t, const DynParams& d) {
    JointMatrix M;
    M << d(0) + 2 * d(1) * t.c2, d(2) + d(1) * t.c2, d(2) + d(1) * t.c2, d(2);
    return M;
  }
  static JointVector coriolis(const Workspace& t, const JointVector& qd, const DynParams& d) {
    const double h = d(1) * t.s2;
    return {-h * (2 * qd(0) + qd(1)) * qd(1), h * qd(0) * qd(0)};
  }
  static JointVector gravity(const Workspace& t, const DynParams& d) {
    return {d(3) * t.c1 + d(4) * t.c12, d(4) * t.c12};
  }
  // Y_k theta_k = J qd, Y_d theta_d = M qdd + C qd + g, Y_e theta_k = J^T f_e.
  static Eigen::Matrix2d kinematic_regressor(const Workspace& t, const JointVector& qd) {
    const double w12 = qd(0) + qd(1);
    Eigen::Matrix2d Y;
    Y << -t.s1 * qd(0), -t.s12 * w12, t.c1 * qd(0), t.c12 * w12;
    return Y;
  }
  static Eigen::Matrix<double, 2, 5> dynamic_regressor(const Workspace& t, const JointVector& qd,
                                                       const JointVector& qdd) {
    Eigen::Matrix<double, 2, 5> Y;
    Y << qdd(0), (2 * qdd(0) + qdd(1)) * t.c2 - (2 * qd(0) + qd(1)) * qd(1) * t.s2, qdd(1), t.c1,
        t.c12,  //
        0, qdd(0) * t.c2 + qd(0) * qd(0) * t.s2, qdd(0) + qdd(1), 0, t.c12;
    return Y;
  }
  static Eigen::Matrix2d contact_regressor(const Workspace& t, const TaskVector& fe) {
    const double e1 = -t.s1 * fe(0) + t.c1 * fe(1), e12 = -t.s12 * fe(0) + t.c12 * fe(1);
    Eigen::Matrix2d Y;
    Y << e1, e12, 0, e12;
    return Y;
  }
  // M(q, theta_d) > 0 for all q: d > 0 and d (a - d) > b^2.
  static void validate(const KinParams& k, const DynParams& d, const char* where,
                       const char* kin_name, const char* dyn_name) {
    if (!(k(0) > 0 && k(1) > 0)) {
      throw std::invalid_argument(std::string(where) + ": " + kin_name + " must be positive");
    }
    if (!(d(2) > 0 && d(2) * (d(0) - d(2)) > d(1) * d(1))) {
      throw std::invalid_argument(std::string(where) + ": " + dyn_name +
                                  " gives an inertia that is not positive definite");
    }
  }

  // What the simulator calls: the same functions at the arm's true parameters.
  TaskVector position(const Workspace& t) const {
    return {l1 * t.c1 + l2 * t.c12, l1 * t.s1 + l2 * t.s12};
  }
  Eigen::Matrix2d jacobian(const Workspace& t) const { return jacobian(t, theta_k()); }
  JointMatrix inertia(const Workspace& t) const { return inertia(t, theta_d()); }
  JointVector coriolis(const Workspace& t, const JointVector& qd) const {
    return coriolis(t, qd, theta_d());
  }
  JointVector gravity(const Workspace& t) const { return gravity(t, theta_d()); }
  const Friction& friction() const { return friction_; }

  // What ictl::check_model also reads, where given: the true parameters, the plant's
  // (dJ/dq qd) qd, and the potential energy whose gradient g must be.
  KinParams kinematic_parameters() const { return theta_k(); }
  DynParams dynamic_parameters() const { return theta_d(); }
  TaskVector jacobian_dot_qdot(const Workspace& t, const JointVector& qd) const {
    return jacobian_dot_qdot(t, qd, theta_k());
  }
  double potential_energy(const Workspace& t) const {
    const DynParams d = theta_d();
    return d(3) * t.s1 + d(4) * t.s12;
  }

 private:
  Friction friction_{JointVector(0.5, 0.2), JointVector::Zero(), JointVector::Zero()};
};

}  // namespace user

int main() try {
  // --- Step 2: check the model before trusting it. ----------------------------------------------
  const user::MyArm arm;
  const ictl::ModelReport report = ictl::check_model(arm);
  std::printf("model check:\n%s", report.report().c_str());
  if (!report.ok()) {
    return 1;
  }

  // --- Step 3: the law, with link lengths and inertial parameters unknown to it. ----------------
  using Law = ictl::AdaptiveImpedanceController<user::MyArm>;
  Law::Gains g;
  g.M_d << 2, 2;
  g.B_d << 50, 50;
  g.K_d << 150, 150;
  g.K_D << 2000, 2000;
  g.Gamma_d << 50, 0.005, 0.05, 20, 0.5;
  g.Gamma_k << 1.2, 1.2;
  g.Lambda_k << 50, 50;
  g.lambda = 10;
  g.lambda_a = 1.0 / 60;
  user::MyArm::DynParams theta_d0 = arm.theta_d() * 0.7;  // 30 % low
  Law::Options o;
  o.torque_limit << 150, 15;  // the actuators of [AI] Section 5
  const Law law(arm, ictl::PdPotential<double, 2>({15000, 15000}), g, theta_d0, {0.4, 0.25}, o);

  // --- Step 4: track a Lissajous curve in free space in the library's simulator. ----------------
  const ictl::LissajousPath<double> path({0.3, 0.25}, 0.1, 3.0, 2.0);
  using Loop =
      ictl::ClosedLoop<user::MyArm, Law, ictl::FreeSpace<double, 2>, ictl::LissajousPath<double>>;
  const Loop loop(arm, law, {}, path);
  const auto q0 = ictl::inverse_kinematics(arm, path.at(0).x, Eigen::Vector2d(0.3, 1.2));
  if (!q0) {
    std::fprintf(stderr, "bring_your_own_arm: start out of reach\n");
    return 1;
  }
  ictl::SimulationSettings settings;
  settings.duration = 10.0;
  double error_tail = 0;
  Eigen::Vector2d thk = Eigen::Vector2d::Zero();
  ictl::simulate(loop, loop.initial_state(*q0, Eigen::Vector2d::Zero()), settings,
                 [&](double t, const Loop::State& X) {
                   const auto sig = loop.signals(t, X);
                   if (t >= 9.0) {
                     error_tail =
                         std::max(error_tail, (sig.reference.x - sig.measurement.x).norm());
                   }
                   thk = sig.controller_state.theta_k_hat();
                 });
  std::printf(
      "last second: max |x_d - x| = %.3g mm; theta_k^ = (%.4f, %.4f) m, true (%.2f, %.2f)\n",
      1e3 * error_tail, thk(0), thk(1), arm.l1, arm.l2);
  return error_tail < 5e-3 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bring_your_own_arm: %s\n", e.what());
  return 1;
}
