// Chains from URDF (ictl::urdf): the papers' robots load as their code twins (so as the closed
// forms); the Panda reproduces the published check values of ../shared/ARM7.md section 4 (copied
// here: flange positions, gravity torques, the diagonal of M), its regressors hold at 10^4 states,
// its M, C qd, g and kinematics equal Orocos KDL's from the same file (kdl_parser); and every URDF
// the chain cannot represent is rejected naming the link or joint.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <string>

#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/models/check.hpp"
#include "ictl/urdf/load.hpp"
#include "support/rejection.hpp"

#ifdef ICTL_HAVE_KDL_PARSER
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

namespace {

using Vec3 = Eigen::Vector3d;
using Panda = ictl::ChainModel<double, 7>;
using Vec7 = Panda::JointVector;

std::string urdf(const char* name) { return std::string(ICTL_MODEL_DIR) + "/urdf/" + name; }

Panda panda(double g0 = 9.81) {
  ictl::ChainDescription d =
      ictl::urdf::load_chain(urdf("panda.urdf"), "panda_link0", "panda_link8");
  d.gravity = Vec3(0, 0, -g0);
  return Panda(d);
}

Vec7 ready() {
  Vec7 q;
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

template <class A, class B>
double rel(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

// Every function of two chains of the same robot at random states.
template <class C>
double largest_difference(const C& a, const C& b, unsigned seed, double range = 3) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-range, range);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    typename C::JointVector q, qd, qdd;
    for (int i = 0; i < C::kDof; ++i) {
      q(i) = u(gen);
      qd(i) = u(gen);
      qdd(i) = u(gen);
    }
    if (a.prismatic(C::kDof - 1)) {
      q(C::kDof - 1) = 0.3 + 0.1 * u(gen);
    }
    const auto wa = a.workspace(q);
    const auto wb = b.workspace(q);
    worst =
        std::max({worst, rel(a.position(wa), b.position(wb)), rel(a.jacobian(wa), b.jacobian(wb)),
                  rel(a.jacobian_dot_qdot(wa, qd), b.jacobian_dot_qdot(wb, qd)),
                  rel(a.inertia(wa), b.inertia(wb)),
                  rel(a.inverse_dynamics(wa, qd, qdd), b.inverse_dynamics(wb, qd, qdd))});
  }
  return worst;
}

TEST(ChainUrdf, ThePapersRobotsLoadAsTheirCodeTwins) {
  using Arm = ictl::ChainModel<double, 2, 2>;
  const Arm arm_urdf(ictl::urdf::load_chain(urdf("two_link_arm.urdf"), "base", "tool"),
                     ictl::chains::planar_xz(), {});
  const Arm arm_code(ictl::chains::two_link_arm(), ictl::chains::planar_xz(), {});
  using C3 = ictl::ChainModel<double, 3>;
  const C3 scara_urdf(ictl::urdf::load_chain(urdf("scara.urdf"), "base", "quill"));
  const C3 rotradi_urdf(ictl::urdf::load_chain(urdf("rotradi.urdf"), "base", "tool"));
  const double a = largest_difference(arm_urdf, arm_code, 1);
  const double s = largest_difference(scara_urdf, C3(ictl::chains::scara()), 2);
  const double r = largest_difference(rotradi_urdf, C3(ictl::chains::rotradi()), 3);
  std::printf("URDF against code: 2-DOF %.3g, SCARA %.3g, ROTRADI %.3g\n", a, s, r);
  EXPECT_LT(std::max({a, s, r}), 1e-12);
  EXPECT_EQ(scara_urdf.friction().coulomb_positive(), Vec3(6.571, 1.008, 0.7));
  EXPECT_EQ(scara_urdf.upper_limits()(2), 0.6);
}

TEST(ChainUrdf, ThePandaReproducesThePublishedValues) {
  // ../shared/ARM7.md section 4, computed there independently from the published tables.
  const Panda p0 = panda(9.80665);
  EXPECT_EQ(p0.joint_name(3), "panda_joint4");
  EXPECT_NEAR(p0.lower_limits()(3), -3.0718, 1e-15);
  const auto w0 = p0.workspace(Vec7::Zero());
  EXPECT_LT((p0.position(w0) - Vec3(0.0880, 0.0, 0.9260)).norm(), 1e-12);
  const auto wr = p0.workspace(ready());
  EXPECT_LT((p0.position(wr) - Vec3(0.30689, 0.0, 0.59028)).norm(), 1e-5);
  const Vec3 origins[] = {Vec3(0, 0, 0.333),        Vec3(0, 0, 0.333),
                          Vec3(-0.2234, 0, 0.5564), Vec3(-0.1651, 0, 0.6148),
                          Vec3(0.2189, 0, 0.6973),  Vec3(0.2189, 0, 0.6973),
                          Vec3(0.3069, 0, 0.6973)};
  for (int k = 0; k < 7; ++k) {
    EXPECT_LT((wr.o[k] - origins[k]).norm(), 1e-4) << "o" << k + 1;
  }
  Vec7 g_ready, g_zero, diag;
  g_ready << 0, -1.7708, -0.6438, 18.5672, 0.6336, 1.6931, 0;
  g_zero << 0, -3.4333, 0, -3.2561, 0, 1.6936, 0;
  diag << 0.4612, 1.4450, 0.8789, 0.7887, 0.02785, 0.03256, 0.00491;
  EXPECT_LT((p0.gravity(wr) - g_ready).cwiseAbs().maxCoeff(), 1e-4) << p0.gravity(wr).transpose();
  EXPECT_LT((p0.gravity(w0) - g_zero).cwiseAbs().maxCoeff(), 1e-4) << p0.gravity(w0).transpose();
  const Panda::JointMatrix M = p0.inertia(wr);
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(M(k, k), diag(k), 0.51e-4 * std::max(1.0, diag(k) / 0.01)) << "M" << k + 1;
  }
  const double smallest = ictl::linalg::symmetric_eigenvalues(M)(0);  // (tests/test_linalg.cpp)
  EXPECT_NEAR(smallest, 0.0047, 0.5e-4);
  // MuJoCo's default gravity: 18.5736 on joint 4 at the ready pose.
  EXPECT_NEAR(panda(9.81).gravity(wr)(3), 18.5736, 1e-4);
}

TEST(ChainUrdf, ThePandasRegressorsHoldAtTenThousandStates) {
  using PandaK = ictl::ChainModel<double, 7, 3, 3>;  // the tool offset uncertain in x, y, z
  const PandaK p(
      ictl::urdf::load_chain(urdf("panda.urdf"), "panda_link0", "panda_link8", Vec3(0, 0, 0.1)),
      Eigen::Matrix3d::Identity(),
      {ictl::UncertainTranslation{"tool", Vec3::UnitX()},
       ictl::UncertainTranslation{"tool", Vec3::UnitY()},
       ictl::UncertainTranslation{"tool", Vec3::UnitZ()}});
  EXPECT_LT((p.kinematic_parameters() - Vec3(0, 0, 0.207)).norm(), 1e-15);  // flange + 0.1 m
  std::mt19937 gen(8);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst_d = 0, worst_k = 0, worst_e = 0;
  for (int n = 0; n < 10000; ++n) {
    Vec7 q, qd, qdd;
    for (int i = 0; i < 7; ++i) {
      q(i) = 3 * u(gen);
      qd(i) = 2 * u(gen);
      qdd(i) = 10 * u(gen);
    }
    const Vec3 fe(50 * u(gen), 50 * u(gen), 50 * u(gen));
    PandaK::DynParams th = p.dynamic_parameters();  // also at a perturbed parameter vector
    for (int i = 0; i < th.size(); ++i) {
      th(i) *= 1 + 0.3 * u(gen);
    }
    const Vec3 tk = p.kinematic_parameters() + Vec3(0.02 * u(gen), 0.02 * u(gen), 0.05 * u(gen));
    const auto w = p.workspace(q);
    const auto Yd = p.dynamic_regressor(w, qd, qdd);
    worst_d = std::max({worst_d, rel(Yd * p.dynamic_parameters(), p.inverse_dynamics(w, qd, qdd)),
                        rel(Yd * th, p.inverse_dynamics(w, qd, qdd, th))});
    worst_k = std::max(worst_k, rel(p.kinematic_regressor(w, qd) * tk + p.known_velocity(w, qd),
                                    p.jacobian(w, tk) * qd));
    worst_e = std::max(worst_e, rel(p.contact_regressor(w, fe) * tk + p.known_contact_torque(w, fe),
                                    p.jacobian(w, tk).transpose() * fe));
  }
  std::printf("10^4 states: Y_d %.3g, Y_k %.3g, Y_e %.3g\n", worst_d, worst_k, worst_e);
  EXPECT_LT(std::max({worst_d, worst_k, worst_e}), 1e-12);
  // The other identities (J and (dJ/dq qd) qd by differences, g = dU/dq, M > 0, the Christoffel
  // vector, the bounds) at 1000 states within the joint limits.
  ictl::ModelCheckSettings<7> s;
  s.q_min = p.lower_limits();
  s.q_max = p.upper_limits();
  const auto r = ictl::check_model(p, s);
  EXPECT_TRUE(r.ok()) << r.report();
}

TEST(ChainUrdf, ThePandasCertifiedBoundsHoldAtTenToTheFiveConfigurations) {
  const Panda p = panda();
  const auto s = p.sampled_bounds(100000, 9);
  const Eigen::IOFormat row(4, Eigen::DontAlignCols, ", ", ", ");
  std::cout << "Panda: B_g = (" << p.gravity_bound().transpose().format(row) << "), sampled ("
            << s.gravity.transpose().format(row) << ")\n       B_J = ("
            << p.jacobian_bound().transpose().format(row) << "), sampled ("
            << s.jacobian.transpose().format(row) << ")\n";
  EXPECT_TRUE((s.gravity.array() <= p.gravity_bound().array() + 1e-12).all());
  EXPECT_TRUE((s.jacobian.array() <= p.jacobian_bound().array() + 1e-12).all());
}

#ifdef ICTL_HAVE_KDL_PARSER
TEST(ChainUrdf, ThePandaEqualsOrocosKdlFromTheSameFile) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(urdf("panda.urdf"), tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("panda_link0", "panda_link8", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 7u);
  const Panda p = panda(9.81);
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  KDL::ChainIdSolver_RNE rne(chain, KDL::Vector(0, 0, -9.81));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  std::mt19937 gen(10);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    KDL::JntArray q(7), qd(7), qdd(7), tau(7), cor(7), grav(7);
    Vec7 qv, qdv, qddv;
    for (int i = 0; i < 7; ++i) {
      q(i) = qv(i) = u(gen);
      qd(i) = qdv(i) = u(gen);
      qdd(i) = qddv(i) = 4 * u(gen);
    }
    KDL::JntSpaceInertiaMatrix M(7);
    dyn.JntToMass(q, M);
    dyn.JntToCoriolis(q, qd, cor);
    dyn.JntToGravity(q, grav);
    KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
    rne.CartToJnt(q, qd, qdd, none, tau);
    KDL::Frame F;
    fk.JntToCart(q, F);
    KDL::Jacobian J(7);
    jac.JntToJac(q, J);
    const auto w = p.workspace(qv);
    worst =
        std::max({worst, rel(p.inertia(w), M.data), rel(p.coriolis(w, qdv), cor.data),
                  rel(p.gravity(w), grav.data), rel(p.inverse_dynamics(w, qdv, qddv), tau.data),
                  rel(p.position(w), Vec3(F.p.x(), F.p.y(), F.p.z())),
                  rel(p.jacobian(w), Eigen::Matrix<double, 3, 7>(J.data.topRows<3>())),
                  rel(p.orientation(w),
                      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(F.M.data)),
                  rel(p.angular_jacobian(w), Eigen::Matrix<double, 3, 7>(J.data.bottomRows<3>()))});
  }
  std::printf("Panda against KDL: largest relative difference %.3g\n", worst);
  EXPECT_LT(worst, 1e-10);
}
#endif

// --- Rejections
// -----------------------------------------------------------------------------------

std::string load_text(const std::string& joints_and_links, const char* tip = "b") {
  const std::string xml = R"(<?xml version="1.0"?><robot name="t"><link name="base"/>
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0"
    izz="0.1"/></inertial></link>
    <joint name="ja" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)" +
                          joints_and_links + "</robot>";
  return ictl_support::rejection(
      [&] { ictl::ChainModel<double, 2> c(ictl::urdf::load_chain_from_string(xml, "base", tip)); });
}

const char* kLinkB = R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0"
    ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";

TEST(ChainUrdf, EveryUrdfTheChainCannotRepresentIsRejectedByName) {
  auto joint = [](const char* type, const char* extra = "") {
    return std::string(R"(<joint name="jb" type=")") + type +
           R"("><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/>)" + extra + "</joint>";
  };
  auto expect = [](const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg;
  };
  EXPECT_EQ(load_text(std::string(kLinkB) + joint("continuous", R"(<axis xyz="0 1 0"/>)")),
            "accepted");
  expect(load_text(std::string(kLinkB) + joint("floating")), "joint 'jb' is floating, planar");
  expect(load_text(std::string(kLinkB) + joint("planar", R"(<axis xyz="0 1 0"/>)")),
         "joint 'jb' is floating, planar");
  expect(load_text(std::string(kLinkB) + joint("continuous", R"(<axis xyz="0 0 0"/>)")),
         "joint 'jb': the axis is zero");
  // A moving branch off the chain at link a.
  const std::string branch = std::string(kLinkB) + joint("continuous", R"(<axis xyz="0 1 0"/>)") +
                             R"(<link name="c"><inertial><mass value="1"/><inertia ixx="0.1"
      ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="jc" type="revolute"><parent link="a"/><child link="c"/><axis xyz="1 0 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  expect(load_text(branch), "joint 'jc' branches off the chain at link 'a' and moves");
  expect(load_text(std::string(kLinkB) + joint("continuous", R"(<axis xyz="0 1 0"/>)"), "nolink"),
         "no link named 'nolink'");
  // Unphysical bodies.
  const std::string heavy = R"(<link name="b"><inertial><mass value="-2"/><inertia ixx="0.1"
      ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";
  expect(load_text(heavy + joint("continuous", R"(<axis xyz="0 1 0"/>)")),
         "body 'b': mass = -2 must be > 0");
  const std::string flat = R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0"
      ixz="0" iyy="0.1" iyz="0" izz="0.5"/></inertial></link>)";
  expect(load_text(flat + joint("continuous", R"(<axis xyz="0 1 0"/>)")),
         "body 'b': the inertia violates the triangle inequality");
  // Three moving joints for a model of two.
  const std::string three = std::string(kLinkB) + joint("continuous", R"(<axis xyz="0 1 0"/>)") +
                            R"(<link name="c"><inertial><mass value="1"/><inertia ixx="0.1"
      ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="jc" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  expect(load_text(three, "c"), "3 moving joints, but the model has N = 2");
  // urdfdom's reason is in the message: a missing file, an empty text, two roots, NaN in an origin.
  expect(ictl_support::rejection([] { ictl::urdf::load_chain("/no/such.urdf", "a", "b"); }),
         "/no/such.urdf does not parse as URDF: urdfdom: ");
  expect(ictl_support::rejection([] { ictl::urdf::load_chain_from_string("", "a", "b"); }),
         "the text does not parse as URDF: urdfdom: ");
  expect(load_text(std::string(kLinkB) + R"(<link name="other"/>)" +
                   joint("continuous", R"(<axis xyz="0 1 0"/>)")),
         "urdfdom: ");
  expect(load_text(std::string(kLinkB) +
                   R"(<joint name="jb" type="continuous"><parent link="a"/><child link="b"/>
                   <origin xyz="0 nan 0.3"/><axis xyz="0 1 0"/></joint>)"),
         "urdfdom: ");
  // An inertial urdfdom cannot read: it used to drop it (with a line on stderr) and the arm lost
  // the link's mass; now the file is refused with urdfdom's reason.
  const std::string unread = R"(<link name="b"><inertial><origin xyz="0 nan 0"/><mass
      value="0.8"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
      </link>)";
  const std::string dropped = load_text(unread + joint("continuous", R"(<axis xyz="0 1 0"/>)"));
  EXPECT_NE(dropped, "accepted");
  std::printf("an unreadable inertial: %s\n", dropped.c_str());
  // A mimic joint would become an independent one.
  expect(load_text(std::string(kLinkB) +
                   joint("continuous", R"(<axis xyz="0 1 0"/><mimic joint="ja" multiplier="2"/>)")),
         "joint 'jb' mimics joint 'ja': a chain's joints move independently");
  // Links that are each other's parents, away from the root: the walk up from the tip used to
  // run until memory ran out.
  const std::string cycle = std::string(kLinkB) + R"(<link name="c"/>
      <joint name="jb" type="continuous"><parent link="c"/><child link="b"/><axis xyz="0 1 0"/>
      </joint><joint name="jc" type="continuous"><parent link="b"/><child link="c"/>
      <axis xyz="0 1 0"/></joint>)";
  expect(load_text(cycle), "link 'b' is its own ancestor: the joints above 'b' form a cycle");
  // A moving joint below the tip: the message says why and what to do.
  expect(load_text(branch, "a"), "joint 'jb' below the tip link (at 'a') moves");
}

// The arm without what it holds: loaded to the flange with what hangs below it left out (a moving
// finger included), it is the bare arm; the tool given back with with_payload is the arm that
// holds it, as the URDF with the tool welded loads, and the tool point stays where it was.
TEST(ChainUrdf, TheTipAndWhatHangsBelowItAreChosen) {
  const std::string arm = R"(<?xml version="1.0"?><robot name="t"><link name="base"/>
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0"
    izz="0.1"/></inertial></link>
    <joint name="ja" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <link name="flange"><inertial><origin xyz="0.1 0 0"/><mass value="2"/><inertia ixx="0.02"
    ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
    <joint name="jb" type="revolute"><parent link="a"/><child link="flange"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>)";
  const std::string tool =
      R"(<link name="tool"><inertial><origin xyz="0 0 0.05"/><mass value="0.5"/>
    <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.001"/></inertial></link>
    <joint name="tool_joint" type="fixed"><parent link="flange"/><child link="tool"/>
    <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/></joint>
    <link name="finger"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4"
    iyz="0" izz="1e-4"/></inertial></link>
    <joint name="finger_joint" type="prismatic"><parent link="tool"/><child link="finger"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>)";
  using Arm = ictl::ChainModel<double, 2>;
  const Eigen::Vector3d point(0.3, 0, 0);  // the tool point in the flange's frame
  const Arm bare(ictl::urdf::load_chain_from_string(arm + "</robot>", "base", "flange", point));
  const std::string with_tool = arm + tool + "</robot>";
  // merge: the moving finger below the tip is refused; ignore: the bare arm, exactly.
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::urdf::load_chain_from_string(with_tool, "base", "flange", point);
            }).find("joint 'finger_joint' below the tip link"),
            std::string::npos);
  const auto flange = ictl::urdf::load_chain_from_string(with_tool, "base", "flange", point,
                                                         ictl::urdf::BelowTip::ignore);
  const Arm loaded(flange);
  const Eigen::Vector2d q(0.4, -0.9), qd(0.3, 0.5);
  const auto wb = bare.workspace(q), wl = loaded.workspace(q);
  EXPECT_EQ(loaded.inertia(wl), bare.inertia(wb));
  EXPECT_EQ(loaded.position(wl), bare.position(wb));
  // The tool as a payload: the arm holding it rigidly (finger fixed), as the URDF loads it.
  std::string rigid = with_tool;
  rigid.replace(rigid.find(R"(type="prismatic")"), 16, R"(type="fixed")");
  const Arm holding(ictl::urdf::load_chain_from_string(rigid, "base", "flange", point));
  ictl::ChainBody tool_body;
  tool_body.name = "tool";
  tool_body.mass = 0.5;
  tool_body.com = Eigen::Vector3d(0, 0, 0.05);
  tool_body.inertia = Eigen::Vector3d(0.004, 0.004, 0.001).asDiagonal();
  ictl::ChainBody finger;
  finger.name = "finger";
  finger.mass = 0.1;
  finger.inertia = 1e-4 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Arm payload(ictl::with_payload(
      ictl::with_payload(flange, tool_body, R, Eigen::Vector3d(0.2, 0, 0)), finger));
  const auto wh = holding.workspace(q), wp = payload.workspace(q);
  EXPECT_LT((payload.inertia(wp) - holding.inertia(wh)).norm(), 1e-14);
  EXPECT_LT((payload.gravity(wp) - holding.gravity(wh)).norm(), 1e-13);
  EXPECT_LT((payload.coriolis(wp, qd) - holding.coriolis(wh, qd)).norm(), 1e-14);
  EXPECT_LT((payload.position(wp) - bare.position(wb)).norm(), 1e-15);  // the same tool point
  EXPECT_GT((payload.inertia(wp) - bare.inertia(wb)).norm(), 0.01);     // and a heavier arm
  ictl::ChainBody bad = tool_body;
  bad.mass = -1;
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::with_payload(flange, bad);
            }).find("body 'tool': mass = -1 must be > 0"),
            std::string::npos);
}

}  // namespace
