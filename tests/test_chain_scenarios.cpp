// Both laws on the chain versions of the papers' robots, against the closed-form runs: the
// stiffness scenarios agree to round-off (the same model, the same law); the adaptive law agrees to
// round-off where both estimate the same parameters (theta_k = (l1, l2), theta_d known), and with
// every inertial parameter adapted (20 body parameters on the chain against the paper's 5 lumped
// ones, so Gamma_d acts in other coordinates) it tracks as well.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "ictl/ictl.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Every logged q, u of a stiffness scenario, closed form or chain.
std::vector<Eigen::VectorXd> stiffness_trace(ictl::scenarios::StiffnessScenario s, bool chain) {
  s.chain = chain;
  std::vector<Eigen::VectorXd> out;
  ictl::scenarios::run(s, [&](const auto&, const auto& sig) {
    Eigen::VectorXd v(6);
    v << sig.measurement.q, sig.output.u;
    out.push_back(v);
  });
  return out;
}

// One test per scenario, so that ctest runs them side by side (each is a 5-13 s run, twice).
ictl::scenarios::StiffnessScenario stiffness_scenario(int i) {
  switch (i) {
    case 0:
      return ictl::scenarios::stiffness_t1_rotradi();
    case 1:
      return ictl::scenarios::stiffness_t1_scara();
    case 2:
      return ictl::scenarios::stiffness_t2_rotradi();
    case 3:
      return ictl::scenarios::stiffness_t2_scara();
    case 4:
      return ictl::scenarios::stiffness_t3a_rotradi();
    default:
      return ictl::scenarios::stiffness_t3b_rotradi();
  }
}

class EveryStiffnessScenario : public ::testing::TestWithParam<int> {};

TEST_P(EveryStiffnessScenario, AgreesWithTheClosedForm) {
  // Measured: at most 2.3e-12 (rad, m or N m) over the 5-13 s runs, through contact and the
  // SCARA's stick-slip; the bound leaves room for round-off to grow through the switchings.
  const ictl::scenarios::StiffnessScenario s = stiffness_scenario(GetParam());
  const auto a = stiffness_trace(s, false);
  const auto b = stiffness_trace(s, true);
  ASSERT_EQ(a.size(), b.size()) << s.name;
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, (a[k] - b[k]).cwiseAbs().maxCoeff());
  }
  std::printf("%-22s chain against closed form: max |difference| of q, u = %.3g\n", s.name.c_str(),
              d);
  EXPECT_LT(d, 1e-9) << s.name;
}

INSTANTIATE_TEST_SUITE_P(ChainScenarios, EveryStiffnessScenario, ::testing::Range(0, 6),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return stiffness_scenario(info.param).name;
                         });

// [AI] Test 1 (viscous friction only) on a plant and a law of the same model type.
template <class Model>
std::vector<Eigen::VectorXd> impedance_trace(const Model& plant, const Model& law_model,
                                             const typename Model::DynParams& theta_d0,
                                             const typename Model::DynParams& gamma_d,
                                             double duration) {
  auto s = ictl::scenarios::impedance_t1_lissajous();
  using Law = ictl::AdaptiveImpedanceController<Model>;
  typename Law::Gains g;
  g.M_d = s.gains.M_d;
  g.B_d = s.gains.B_d;
  g.K_d = s.gains.K_d;
  g.K_D = s.gains.K_D;
  g.Gamma_d = gamma_d;
  g.Gamma_k = s.gains.Gamma_k;
  g.Lambda_k = s.gains.Lambda_k;
  g.lambda = s.gains.lambda;
  g.lambda_a = s.gains.lambda_a;
  const Law law(law_model, ictl::PdPotential<double, 2>(s.K_P), g, theta_d0, s.theta_k0,
                Law::Options::unclipped());
  using Loop =
      ictl::ClosedLoop<Model, Law, ictl::FreeSpace<double, 2>, ictl::LissajousPath<double>>;
  const Loop loop(plant, law, {}, ictl::LissajousPath<double>(s.x_o, s.rho, s.omega_a, s.omega_b));
  ictl::SimulationSettings set;
  set.duration = duration;
  std::vector<Eigen::VectorXd> out;
  const auto q0 = ictl::scenarios::initial_joints(s);
  ictl::simulate(loop, loop.initial_state(q0, Vec2::Zero()), set,
                 [&](double t, const typename Loop::State& X) {
                   const auto sig = loop.signals(t, X);
                   Eigen::VectorXd v(8);
                   v << sig.measurement.q, sig.output.u, sig.controller_state.theta_k_hat(),
                       sig.reference.x - sig.measurement.x;
                   out.push_back(v);
                 });
  return out;
}

using ArmChain = ictl::ChainModel<double, 2, 2, 2>;
ArmChain arm_chain() {
  ictl::ChainDescription d = ictl::chains::two_link_arm();
  for (auto& j : d.joints) {
    j.coulomb = 0;
  }
  return ArmChain(d, ictl::chains::planar_xz(),
                  {ictl::UncertainTranslation{"joint2", Vec3(0, 0, -1)},
                   ictl::UncertainTranslation{"tool", Vec3(0, 0, -1)}});
}

TEST(ChainScenarios, TheAdaptiveLawAgreesWhereBothEstimateTheSameParameters) {
  // theta_k = (l1, l2) adapted from (0.5, 0.6) as in [AI] Test 1; theta_d at its true value and
  // Gamma_d = 1e-12 (the law needs Gamma_d > 0): then the closed form and the chain run one law.
  // Measured over 3 s: 1.1e-13 rad.
  using Arm = ictl::TwoLinkArm<double>;
  const Arm arm(Arm::table1_kinematics(), Arm::Bodies().theta_d(),
                Arm::Friction(Vec2(2.288, 0.175), Vec2::Zero(), Vec2::Zero()));
  const ArmChain chain = arm_chain();
  const auto a =
      impedance_trace(arm, arm, arm.dynamic_parameters(), Arm::DynParams::Constant(1e-12), 3.0);
  const auto b = impedance_trace(chain, chain, chain.dynamic_parameters(),
                                 ArmChain::DynParams::Constant(1e-12), 3.0);
  ASSERT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, (a[k].head<2>() - b[k].head<2>()).cwiseAbs().maxCoeff());
  }
  std::printf(
      "[AI] Test 1, theta_k adapted: chain against closed form max |dq| = %.3g rad; "
      "theta_k^(3 s) = (%.5f, %.5f) and (%.5f, %.5f)\n",
      d, a.back()(4), a.back()(5), b.back()(4), b.back()(5));
  EXPECT_LT(d, 1e-7);
  EXPECT_GT((a.back().segment<2>(4) - Vec2(0.5, 0.6)).norm(), 0.05);  // the estimate did move
}

TEST(ChainScenarios, WithEveryInertialParameterAdaptedTheChainTracksAsWell) {
  // Both laws start 20 % low on every inertial parameter and adapt it: the paper's 5 lumped ones
  // with Gamma_d / 10 (the paper's needs a finer step than 1e-4 s in this setting), the chain's 20
  // body parameters each with a gain of the order of the lumped one it feeds. The runs differ (the
  // gains act in different coordinates) and both track: measured last-second error 1.92 mm
  // (closed form) and 0.81 mm (chain), theta_k^ -> (0.45, 0.45) in both.
  using Arm = ictl::TwoLinkArm<double>;
  const Arm arm(Arm::table1_kinematics(), Arm::Bodies().theta_d(),
                Arm::Friction(Vec2(2.288, 0.175), Vec2::Zero(), Vec2::Zero()));
  const ArmChain chain = arm_chain();
  const auto s = ictl::scenarios::impedance_t1_lissajous();
  const auto a = impedance_trace(arm, arm, Arm::DynParams(0.8 * arm.dynamic_parameters()),
                                 Arm::DynParams(0.1 * s.gains.Gamma_d), 10.0);
  ArmChain::DynParams gamma = ArmChain::DynParams::Constant(0.05);
  for (int k = 0; k < 2; ++k) {
    gamma(10 * k) = 20.0;                           // mass
    gamma.segment<3>(10 * k + 1).setConstant(5.0);  // first moments
  }
  const auto b = impedance_trace(
      chain, chain, ArmChain::DynParams(0.8 * chain.dynamic_parameters()), gamma, 10.0);
  auto tail_error = [](const std::vector<Eigen::VectorXd>& tr) {
    double e = 0;
    for (std::size_t k = tr.size() - 1000; k < tr.size(); ++k) {
      e = std::max(e, tr[k].tail<2>().norm());
    }
    return e;
  };
  const double ea = tail_error(a), eb = tail_error(b);
  std::printf(
      "[AI] Test 1, theta_d adapted too: last-second error %.3g mm (closed form), %.3g mm "
      "(chain); theta_k^ (%.4f, %.4f) and (%.4f, %.4f)\n",
      1e3 * ea, 1e3 * eb, a.back()(4), a.back()(5), b.back()(4), b.back()(5));
  EXPECT_LT(ea, 5e-3);
  EXPECT_LT(eb, 5e-3);
  EXPECT_LT((b.back().segment<2>(4) - Vec2(0.45, 0.45)).norm(), 2e-3);
}

}  // namespace
