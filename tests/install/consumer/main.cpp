#include <cstdio>
#include <exception>
#include <fstream>

#include <ictl/ictl.hpp>

int main() try {
  if (!std::ifstream(ICTL_MJCF_DIR "/scara.xml")) {
    std::fprintf(stderr, "no scara.xml in ictl_MJCF_DIR = %s\n", ICTL_MJCF_DIR);
    return 1;
  }
  using Arm = ictl::TwoLinkArm<double>;
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  using Law = ictl::AdaptiveImpedanceController<Arm>;
  Law::Options o;
  o.torque_limit << 150, 15;  // [AI] Section 5's actuators
  const Law law(Arm(), ictl::PdPotential<double, 2>(s.K_P), s.gains, s.theta_d0, s.theta_k0, o);
  Arm::TaskVector x0 = Arm::position(Arm::workspace(Arm::JointVector(0.0, 1.5707963267948966)),
                                     Arm::table1_kinematics());
  ictl::Measurement<double, 2, 2> m;
  m.q << 0.0, 1.5707963267948966;
  m.x = x0;
  const auto out = law.evaluate(m, {}, law.initial_state(m));
  std::printf("ictl %s: u = (%g, %g)\n", ICTL_VERSION_STRING, out.u(0), out.u(1));
  return out.status == ictl::ControlStatus::ok ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
