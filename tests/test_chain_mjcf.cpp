// Chains from MJCF (ictl::mujoco::load_chain): the Panda's M, C qd + g and site Jacobian equal
// MuJoCo's own (mj_fullM, qfrc_bias, mj_jacSite) on the same file to 1e-10; the MJCF and URDF
// Pandas agree; the papers' robots load as their code twins (to the 1e-9 kg m^2 the SCARA's quill
// needs in MuJoCo); every MJCF the chain cannot represent is rejected naming the body or joint.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/mujoco/load.hpp"
#include "ictl/mujoco/plant.hpp"
#include "support/rejection.hpp"
#ifdef ICTL_HAVE_URDF
#include "ictl/urdf/load.hpp"
#endif

namespace {

using Vec3 = Eigen::Vector3d;
using Panda = ictl::ChainModel<double, 7>;
using Vec7 = Panda::JointVector;

std::string mjcf(const char* name) { return std::string(ICTL_MODEL_DIR) + "/mjcf/" + name; }

template <class A, class B>
double rel(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

TEST(ChainMjcf, ThePandaEqualsMuJoCoOnTheSameFile) {
  const auto model = ictl::mujoco::Model::from_file(mjcf("panda.xml"));
  const Panda p(ictl::mujoco::load_chain(model, "panda_link0", "flange"));
  mjModel* m = model.model();
  mjData* d = model.data();
  ASSERT_EQ(m->nv, 7);
  const int site = mj_name2id(m, mjOBJ_SITE, "flange");
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    Vec7 q, qd;
    for (int i = 0; i < 7; ++i) {
      q(i) = d->qpos[i] = u(gen);
      qd(i) = d->qvel[i] = u(gen);
    }
    mj_forward(m, d);
    Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M;
    mj_fullM(m, M.data(), d->qM);
    Eigen::Matrix<double, 3, 7, Eigen::RowMajor> jac;
    mj_jacSite(m, d, jac.data(), nullptr, site);
    const Vec7 bias = Eigen::Map<const Vec7>(d->qfrc_bias);
    const Vec3 x = Eigen::Map<const Vec3>(d->site_xpos + 3 * site);
    const auto w = p.workspace(q);
    worst = std::max({worst, rel(p.inertia(w), Eigen::Matrix<double, 7, 7>(M)),
                      rel(Vec7(p.coriolis(w, qd) + p.gravity(w)), bias),
                      rel(p.jacobian(w), Eigen::Matrix<double, 3, 7>(jac)), rel(p.position(w), x)});
  }
  std::printf("Panda against MuJoCo: largest relative difference %.3g\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT((p.gravity_vector() - Vec3(0, 0, -9.81)).norm(), 1e-15);
}

#ifdef ICTL_HAVE_URDF
// One URDF for both: MuJoCo loads the PUMA 560's URDF itself (merging the tool frame, without a
// site or armature), Model::from_urdf gives it the chain's rotor inertias, and the Plant's tool
// point in the last link's body; M, C qd + g, the tool point and its Jacobian then equal the
// chain's.
TEST(ChainMjcf, MuJoCoLoadsTheUrdfAsTheChainIs) {
  const std::string file = std::string(ICTL_MODEL_DIR) + "/urdf/puma560.urdf";
  const auto chain = ictl::with_armature(ictl::urdf::load_chain(file, "base_link", "tool0"),
                                         {{"joint1", 0.784}, {"joint4", 0.1908}});
  using Puma = ictl::ChainModel<double, 6>;
  using Vec6 = Puma::JointVector;
  const Puma p(chain);
  const auto model = ictl::mujoco::Model::from_urdf(file, chain, 1e-4);
  mjModel* m = model.model();
  ASSERT_EQ(m->nv, 6);
  EXPECT_EQ(model.tool_body(chain), "link6");
  EXPECT_EQ(m->opt.timestep, 1e-4);
  const ictl::mujoco::Plant<6, 3> plant(model, model.tool_body(chain), ictl::normalize(chain).tool,
                                        Eigen::Matrix3d::Identity());
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0;
  for (int n = 0; n < 200; ++n) {
    Vec6 q, qd;
    for (int i = 0; i < 6; ++i) {
      q(i) = u(gen);
      qd(i) = u(gen);
    }
    plant.set_state(q, qd);
    Eigen::Matrix<double, 6, 6> M;
    Vec6 bias;
    plant.dynamics(M, bias);
    Vec3 x;
    Eigen::Matrix<double, 3, 6> J;
    plant.kinematics(x, J);
    const auto w = p.workspace(q);
    worst =
        std::max({worst, rel(p.inertia(w), M), rel(Vec6(p.coriolis(w, qd) + p.gravity(w)), bias),
                  rel(p.jacobian(w), J), rel(p.position(w), x)});
  }
  std::printf("PUMA 560 URDF in MuJoCo against the chain: largest relative difference %.3g\n",
              worst);
  EXPECT_LT(worst, 1e-8);  // MuJoCo's principal-axis form of each inertia: about 1e-9 of it
  EXPECT_NE(ictl_support::rejection([&] {
              auto other = chain;
              other.joints[2].name = "elbow";
              ictl::mujoco::Model::from_urdf(file, other, 1e-4);
            }).find("has no hinge or slide joint 'elbow'"),
            std::string::npos);
}
#endif

// A joint's armature (the rotor inertia MuJoCo adds to M_ii) is the chain's: M equals MuJoCo's,
// and the dynamic regressor leaves it out as the known part (check_model's identity).
TEST(ChainMjcf, ArmatureIsTheChainsAndMuJoCosAlike) {
  const std::string xml =
      R"(<mujoco><worldbody><body name="a"><joint name="ja" type="hinge" axis="0 0 1"
      armature="0.05"/><inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.02 0.03"/>
      <body name="b" pos="0.3 0 0"><joint name="jb" type="hinge" axis="0 1 0" armature="0.002"/>
      <inertial pos="0.1 0 0" mass="0.5" diaginertia="0.001 0.002 0.002"/></body></body>
      </worldbody></mujoco>)";
  const auto model = ictl::mujoco::Model::from_string(xml);
  const ictl::ChainModel<double, 2> c(ictl::mujoco::load_chain(model, "world", "b"));
  EXPECT_EQ(c.armature(), Eigen::Vector2d(0.05, 0.002));
  mjModel* m = model.model();
  mjData* d = model.data();
  d->qpos[0] = 0.3;
  d->qpos[1] = -0.7;
  mj_forward(m, d);
  Eigen::Matrix<double, 2, 2, Eigen::RowMajor> M;
  mj_fullM(m, M.data(), d->qM);
  const auto w = c.workspace(Eigen::Vector2d(0.3, -0.7));
  EXPECT_LT(rel(c.inertia(w), Eigen::Matrix2d(M)), 1e-12);
  const Eigen::Vector2d qdd(1.5, -2.0), qd(0.4, 0.9);
  EXPECT_LT(rel(Eigen::Vector2d(c.dynamic_regressor(w, qd, qdd) * c.dynamic_parameters() +
                                c.armature().cwiseProduct(qdd)),
                c.inverse_dynamics(w, qd, qdd)),
            1e-12);
  const ictl::ChainModel<double, 2> bare(
      ictl::with_armature(ictl::mujoco::load_chain(model, "world", "b"), {{"ja", 0}, {"jb", 0}}));
  EXPECT_NEAR((c.inertia(w) - bare.inertia(w)).trace(), 0.052, 1e-15);
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::with_armature(ictl::mujoco::load_chain(model, "world", "b"), {{"jx", 1}});
            }).find("no moving joint is named 'jx'"),
            std::string::npos);
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::with_armature(ictl::mujoco::load_chain(model, "world", "b"), {{"ja", -1}});
            }).find("armature of joint 'ja' = -1 must be finite and >= 0"),
            std::string::npos);
  for (double bad : {double(NAN), double(INFINITY)}) {
    EXPECT_NE(ictl_support::rejection([&] {
                ictl::with_armature(ictl::mujoco::load_chain(model, "world", "b"), {{"ja", bad}});
              }).find("must be finite and >= 0"),
              std::string::npos);
  }
}

#ifdef ICTL_HAVE_URDF
TEST(ChainMjcf, TheMjcfAndUrdfPandasAgree) {
  const Panda a(ictl::mujoco::load_chain(mjcf("panda.xml"), "panda_link0", "flange"));
  const Panda b(ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/panda.urdf",
                                       "panda_link0", "panda_link8"));
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    Vec7 q, qd, qdd;
    for (int i = 0; i < 7; ++i) {
      q(i) = u(gen);
      qd(i) = u(gen);
      qdd(i) = u(gen);
    }
    const auto wa = a.workspace(q);
    const auto wb = b.workspace(q);
    worst = std::max({worst, rel(a.position(wa), b.position(wb)),
                      rel(a.jacobian(wa), b.jacobian(wb)), rel(a.inertia(wa), b.inertia(wb)),
                      rel(a.inverse_dynamics(wa, qd, qdd), b.inverse_dynamics(wb, qd, qdd))});
  }
  std::printf("MJCF against URDF Panda: %.3g\n", worst);
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(a.lower_limits(), b.lower_limits());
}
#endif

#ifdef ICTL_HAVE_URDF
TEST(ChainMjcf, ThePumaMjcfIsItsUrdfWithTheRotors) {
  // scripts/models/puma560.py writes both files from the same numbers; the MJCF carries the
  // armature the URDF cannot. The tool frame is a site of link 6 in one, a fixed link in the other.
  using Puma = ictl::ChainModel<double, 6>;
  using Vec6 = Puma::JointVector;
  const auto from_mjcf = ictl::mujoco::load_chain(mjcf("puma560.xml"), "base_link", "tool0");
  std::vector<std::pair<std::string, double>> rotors;
  for (const auto& j : from_mjcf.joints) {
    rotors.emplace_back(j.name, j.armature);
  }
  ASSERT_EQ(rotors.size(), 6u);
  EXPECT_NEAR(rotors[1].second, 2.3248, 1e-4);  // G^2 J_m of joint 2 (the script's docstring)
  const Puma a(from_mjcf);
  const Puma b(
      ictl::with_armature(ictl::urdf::load_chain(std::string(ICTL_MODEL_DIR) + "/urdf/puma560.urdf",
                                                 "base_link", "tool0"),
                          rotors));
  const auto model = ictl::mujoco::Model::from_file(mjcf("puma560.xml"));
  const ictl::mujoco::Plant<6, 3> plant(model, "tool0", Eigen::Matrix3d::Identity());
  std::mt19937 gen(13);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0, worst_mj = 0;
  for (int n = 0; n < 500; ++n) {
    Vec6 q, qd, qdd;
    for (int i = 0; i < 6; ++i) {
      q(i) = u(gen);
      qd(i) = u(gen);
      qdd(i) = u(gen);
    }
    const auto wa = a.workspace(q);
    const auto wb = b.workspace(q);
    worst = std::max(
        {worst, rel(a.position(wa), b.position(wb)), rel(a.orientation(wa), b.orientation(wb)),
         rel(a.jacobian(wa), b.jacobian(wb)), rel(a.angular_jacobian(wa), b.angular_jacobian(wb)),
         rel(a.inertia(wa), b.inertia(wb)),
         rel(a.inverse_dynamics(wa, qd, qdd), b.inverse_dynamics(wb, qd, qdd))});
    plant.set_state(q, qd);
    Eigen::Matrix<double, 6, 6> M;
    Vec6 bias;
    plant.dynamics(M, bias);
    Vec3 x;
    Eigen::Matrix<double, 3, 6> J;
    plant.kinematics(x, J);
    worst_mj = std::max({worst_mj, rel(a.inertia(wa), M),
                         rel(Vec6(a.coriolis(wa, qd) + a.gravity(wa)), bias),
                         rel(a.position(wa), x), rel(a.jacobian(wa), J)});
  }
  std::printf("PUMA 560 MJCF against its URDF: %.3g; MuJoCo on the MJCF against the chain: %.3g\n",
              worst, worst_mj);
  EXPECT_LT(worst, 1e-8);     // both files round angles and quaternions to 10 digits
  EXPECT_LT(worst_mj, 1e-8);  // and MuJoCo normalises the quaternions
  EXPECT_EQ(a.lower_limits(), b.lower_limits());
  EXPECT_LT(rel(a.friction().viscous(), b.friction().viscous()), 1e-12);
}
#endif

TEST(ChainMjcf, ThePapersRobotsLoadAsTheirCodeTwins) {
  using C3 = ictl::ChainModel<double, 3>;
  const C3 rotradi(ictl::mujoco::load_chain(mjcf("rotradi.xml"), "world", "end_effector"));
  const C3 scara(ictl::mujoco::load_chain(mjcf("scara.xml"), "world", "end_effector"));
  const ictl::ChainModel<double, 2, 2> arm(
      ictl::mujoco::load_chain(mjcf("two_link_arm.xml"), "world", "end_effector"),
      ictl::chains::planar_xz(), {});
  const C3 rotradi_code(ictl::chains::rotradi()), scara_code(ictl::chains::scara());
  const ictl::ChainModel<double, 2, 2> arm_code(ictl::chains::two_link_arm(),
                                                ictl::chains::planar_xz(), {});
  std::mt19937 gen(13);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  double r = 0, s = 0, a = 0;
  for (int n = 0; n < 500; ++n) {
    const Vec3 q(u(gen), u(gen), 0.2 + 0.1 * u(gen)), qd(u(gen), u(gen), u(gen));
    const auto w1 = rotradi.workspace(q), w2 = rotradi_code.workspace(q);
    r = std::max(
        {r, rel(rotradi.position(w1), rotradi_code.position(w2)),
         rel(rotradi.inertia(w1), rotradi_code.inertia(w2)),
         rel(rotradi.inverse_dynamics(w1, qd, qd), rotradi_code.inverse_dynamics(w2, qd, qd))});
    const auto w3 = scara.workspace(q), w4 = scara_code.workspace(q);
    s = std::max(
        {s, rel(scara.position(w3), scara_code.position(w4)),
         rel(scara.inertia(w3), scara_code.inertia(w4)),
         rel(scara.inverse_dynamics(w3, qd, qd), scara_code.inverse_dynamics(w4, qd, qd))});
    const auto w5 = arm.workspace(q.head<2>()), w6 = arm_code.workspace(q.head<2>());
    a = std::max({a, rel(arm.position(w5), arm_code.position(w6)),
                  rel(arm.inertia(w5), arm_code.inertia(w6)),
                  rel(arm.inverse_dynamics(w5, qd.head<2>(), qd.head<2>()),
                      arm_code.inverse_dynamics(w6, qd.head<2>(), qd.head<2>()))});
  }
  std::printf("MJCF against code: ROTRADI %.3g, SCARA %.3g, 2-DOF %.3g\n", r, s, a);
  EXPECT_LT(r, 1e-12);
  EXPECT_LT(a, 1e-12);
  EXPECT_LT(s, 2e-9);  // the quill's 1e-9 kg m^2 about each axis in the MJCF file
  // MuJoCo's joint damping is the chain's viscous friction.
  EXPECT_EQ(rotradi.friction().viscous(), Vec3(1.0, 2.288, 0.175));
}

// --- Rejections
// -----------------------------------------------------------------------------------

std::string load(const std::string& bodies, const char* tip = "b") {
  const std::string xml =
      R"(<mujoco><compiler angle="radian"/><worldbody><body name="a"><joint name="ja" type="hinge"
      axis="0 0 1"/><inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>)" +
      bodies + "</body></worldbody></mujoco>";
  return ictl_support::rejection([&] {
    const auto model = ictl::mujoco::Model::from_string(xml);
    ictl::ChainModel<double, 2> c(ictl::mujoco::load_chain(model, "world", tip));
  });
}

TEST(ChainMjcf, EveryMjcfTheChainCannotRepresentIsRejectedByName) {
  auto expect = [](const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg;
  };
  const std::string inertial = R"(<inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>)";
  auto body = [&](const std::string& joints, const std::string& extra = "") {
    return R"(<body name="b" pos="0 0 0.3">)" + joints + inertial + extra + "</body>";
  };
  EXPECT_EQ(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0"/>)")), "accepted");
  expect(load(body(R"(<joint name="jb" type="ball"/>)")), "joint 'jb' is a ball or free joint");
  expect(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0"/><joint name="jc" type="hinge"
      axis="1 0 0"/>)")),
         "body 'b' has 2 joints");
  expect(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0" stiffness="2"/>)")),
         "joint 'jb' has a reference position (0) or stiffness (2)");
  expect(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0" ref="0.2"/>)")),
         "joint 'jb' has a reference position (0.2)");
  expect(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0"/>)",
                   R"(<body name="c"><joint name="jc" type="slide" axis="1 0 0"/>)" + inertial +
                       "</body>")),
         "joint 'jc' of body 'c' branches off the chain at body 'b' and moves");
  expect(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0"/>)"), "nothing"),
         "no body or site named 'nothing'");
  // A welded body off the way is merged: the same chain as its mass on b.
  EXPECT_EQ(load(body(R"(<joint name="jb" type="hinge" axis="0 1 0"/>)",
                      R"(<body name="c" pos="0.1 0 0">)" + inertial + "</body>")),
            "accepted");
  EXPECT_NE(ictl_support::rejection([] {
              const auto model = ictl::mujoco::Model::from_file(mjcf("panda.xml"));
              ictl::mujoco::load_chain(model, "panda_link3", "flange");
            }).find("the base body 'panda_link3' moves"),
            std::string::npos);
}

TEST(ChainMjcf, AJointAnchorOffTheBodyOriginMovesTheJointFrame) {
  // The same pendulum twice: a hinge at the body origin with the COM 0.3 m below, and a body whose
  // origin is at the COM with the hinge anchored 0.3 m above it.
  const std::string inertial = R"(mass="2" diaginertia="0.1 0.1 0.05")";
  const auto at_origin = ictl::mujoco::Model::from_string(
      R"(<mujoco><worldbody><body name="p"><joint name="j" type="hinge" axis="0 1 0"/>
         <inertial pos="0 0 -0.3" )" +
      inertial + R"(/><site name="s" pos="0 0 -0.5"/></body>
         </worldbody></mujoco>)");
  const auto anchored = ictl::mujoco::Model::from_string(
      R"(<mujoco><worldbody><body name="p" pos="0 0 -0.3"><joint name="j" type="hinge"
         axis="0 1 0" pos="0 0 0.3"/><inertial pos="0 0 0" )" +
      inertial + R"(/>
         <site name="s" pos="0 0 -0.2"/></body></worldbody></mujoco>)");
  const ictl::ChainModel<double, 1> a(ictl::mujoco::load_chain(at_origin, "world", "s"));
  const ictl::ChainModel<double, 1> b(ictl::mujoco::load_chain(anchored, "world", "s"));
  for (double q : {-1.0, 0.3, 2.0}) {
    const auto wa = a.workspace(Eigen::Matrix<double, 1, 1>(q));
    const auto wb = b.workspace(Eigen::Matrix<double, 1, 1>(q));
    EXPECT_LT((a.position(wa) - b.position(wb)).norm(), 1e-15);
    EXPECT_NEAR(a.inertia(wa)(0, 0), b.inertia(wb)(0, 0), 1e-15);
    EXPECT_NEAR(a.gravity(wa)(0), b.gravity(wb)(0), 1e-14);
  }
}

}  // namespace
