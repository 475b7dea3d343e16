// The generic chain (ictl::ChainModel) in Google Benchmark: the Franka Panda (7 DOF, from its URDF)
// against Orocos KDL built from the same URDF (kdl_parser) and MuJoCo on the same arm's MJCF, for
// the same quantities on the same states, after checking that they agree; both laws' work on the
// chain; the chain against the closed forms on the papers' robots; the cost against N on generated
// chains. Part of ictl_bench (bench_ictl.cpp holds main, which calls check_chain_peers first).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "ictl/ictl.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/urdf/load.hpp"
#include "support/allocation_counter.hpp"
#ifdef ICTL_BENCH_HAVE_KDL_PARSER
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif
#ifdef ICTL_BENCH_HAVE_MUJOCO
#include "ictl/mujoco/plant.hpp"
#endif

namespace ictl_bench {
void check_chain_peers();
}

namespace {

using Vec3 = Eigen::Vector3d;
using Panda = ictl::ChainModel<double, 7>;
using PandaK = ictl::ChainModel<double, 7, 3, 3>;  // the tool offset uncertain in x, y, z
using Vec7 = Panda::JointVector;
constexpr int kStates = 64;

template <int N>
std::array<Eigen::Matrix<double, N, 1>, kStates> random_vectors(unsigned seed, double scale) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::array<Eigen::Matrix<double, N, 1>, kStates> out;
  for (auto& v : out) {
    for (int i = 0; i < N; ++i) {
      v(i) = u(gen);
    }
  }
  return out;
}
const auto q7s = random_vectors<7>(21, 2.5);
const auto qd7s = random_vectors<7>(22, 2.0);
const auto qdd7s = random_vectors<7>(23, 10.0);

template <class F>
void timed(benchmark::State& state, F&& f) {
  const std::int64_t before = ictl_support::allocations();
  int k = 0;
  for (auto _ : state) {
    f(k);
    k = (k + 1) % kStates;
  }
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(ictl_support::allocations() - before),
                         benchmark::Counter::kAvgIterations);
}

std::string model_file(const char* kind, const char* name) {
  return std::string(ICTL_MODEL_DIR) + "/" + kind + "/" + name;
}
const Panda& panda() {
  static const Panda p(
      ictl::urdf::load_chain(model_file("urdf", "panda.urdf"), "panda_link0", "panda_link8"));
  return p;
}
const PandaK& panda_tool() {
  static const PandaK p(ictl::urdf::load_chain(model_file("urdf", "panda.urdf"), "panda_link0",
                                               "panda_link8", Vec3(0, 0, 0.1)),
                        Eigen::Matrix3d::Identity(),
                        {ictl::UncertainTranslation{"tool", Vec3::UnitX()},
                         ictl::UncertainTranslation{"tool", Vec3::UnitY()},
                         ictl::UncertainTranslation{"tool", Vec3::UnitZ()}});
  return p;
}

// --- The Panda: kinematics and dynamics, the library --------------------------------------------

void BM_Panda_PositionJacobian(benchmark::State& s) {
  timed(s, [](int k) {
    const auto w = panda().workspace(q7s[k]);
    benchmark::DoNotOptimize(panda().position(w));
    benchmark::DoNotOptimize(panda().jacobian(w));
  });
}
void BM_Panda_InverseDynamics(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(
        panda().inverse_dynamics(panda().workspace(q7s[k]), qd7s[k], qdd7s[k]));
  });
}
void BM_Panda_M(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(panda().inertia(panda().workspace(q7s[k]))); });
}
void BM_Panda_g(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(panda().gravity(panda().workspace(q7s[k]))); });
}
void BM_Panda_Cqd(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(panda().coriolis(panda().workspace(q7s[k]), qd7s[k]));
  });
}
void BM_Panda_Bias(benchmark::State& s) {  // C qd + g
  timed(s, [](int k) {
    const auto w = panda().workspace(q7s[k]);
    benchmark::DoNotOptimize(Vec7(panda().coriolis(w, qd7s[k]) + panda().gravity(w)));
  });
}
void BM_Panda_DynamicRegressor(benchmark::State& s) {
  timed(s, [](int k) {
    benchmark::DoNotOptimize(
        panda().dynamic_regressor(panda().workspace(q7s[k]), qd7s[k], qdd7s[k]));
  });
}
void BM_Panda_Workspace(benchmark::State& s) {
  timed(s, [](int k) { benchmark::DoNotOptimize(panda().workspace(q7s[k])); });
}
BENCHMARK(BM_Panda_Workspace);
BENCHMARK(BM_Panda_PositionJacobian);
BENCHMARK(BM_Panda_InverseDynamics);
BENCHMARK(BM_Panda_M);
BENCHMARK(BM_Panda_g);
BENCHMARK(BM_Panda_Cqd);
BENCHMARK(BM_Panda_Bias);
BENCHMARK(BM_Panda_DynamicRegressor);

// What one evaluation of each law needs of the model on the Panda: the stiffness law J and g; the
// adaptive law J^, (dJ^/dq qd) qd, M0^, M^, C^ qd, g^ at the estimates and the three regressors
// (the law itself needs a square task; issue-free here: the model's share is what scales with N).
void BM_Panda_StiffnessModelWork(benchmark::State& s) {
  timed(s, [](int k) {
    const auto w = panda().workspace(q7s[k]);
    benchmark::DoNotOptimize(panda().jacobian(w));
    benchmark::DoNotOptimize(panda().gravity(w));
  });
}
void BM_Panda_AdaptiveModelWork(benchmark::State& s) {
  const PandaK& p = panda_tool();
  const PandaK::DynParams thd = 0.9 * p.dynamic_parameters();
  const PandaK::KinParams thk = p.kinematic_parameters() + Vec3(0.01, -0.01, 0.02);
  timed(s, [&](int k) {
    const auto w = p.workspace(q7s[k]);
    benchmark::DoNotOptimize(p.jacobian(w, thk));
    benchmark::DoNotOptimize(p.jacobian_dot_qdot(w, qd7s[k], thk));
    benchmark::DoNotOptimize(p.inertia(w, p.dynamic_parameters()));
    benchmark::DoNotOptimize(p.inertia(w, thd));
    benchmark::DoNotOptimize(p.coriolis(w, qd7s[k], thd));
    benchmark::DoNotOptimize(p.gravity(w, thd));
    benchmark::DoNotOptimize(p.dynamic_regressor(w, qd7s[k], qdd7s[k]));
    benchmark::DoNotOptimize(p.kinematic_regressor(w, qd7s[k]));
    benchmark::DoNotOptimize(p.contact_regressor(w, Vec3(1, 2, 3)));
  });
}
BENCHMARK(BM_Panda_StiffnessModelWork);
BENCHMARK(BM_Panda_AdaptiveModelWork);

// The saturating stiffness law evaluated on the Panda (J^T u_x + g; the bounds of the chain).
using Sat = ictl::LinearTanhSaturation<double>;
using SatD = ictl::HardSaturation<double>;
using PandaStiffness = ictl::SaturatingStiffnessController<Panda, Sat, SatD>;
const PandaStiffness& panda_stiffness() {
  static const PandaStiffness law = [] {
    PandaStiffness::Gains g;
    g.K_P = Vec3(2000, 2000, 2000);
    g.K_D = Vec3(100, 100, 100);
    g.T << 87, 87, 87, 87, 12, 12, 12;
    return PandaStiffness(panda(), g, {Sat(4.5, 5), Sat(4.5, 5), Sat(4.5, 5)},
                          {SatD(2), SatD(2), SatD(2)});
  }();
  return law;
}
void BM_Panda_Stiffness_Evaluate(benchmark::State& s) {
  const PandaStiffness& law = panda_stiffness();
  std::array<PandaStiffness::MeasurementType, kStates> m;
  std::array<PandaStiffness::Reference, kStates> r;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q7s[k];
    m[k].qd = 0.2 * qd7s[k];
    m[k].x = panda().position(panda().workspace(q7s[k]));
    r[k].x = m[k].x + Vec3(0.01, -0.02, 0.005);
  }
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.evaluate(m[k], r[k], {})); });
}
BENCHMARK(BM_Panda_Stiffness_Evaluate);

// The same law on the pose (controllers/pose_stiffness.hpp): the position law against T' plus the
// rotational moment through J_w, on the same states, the orientation 0.2 rad off; /0 holds the
// whole orientation, /1 the 5-row tilt task (the tool's z axis).
using PandaPoseStiffness = ictl::SaturatingPoseStiffnessController<Panda, Sat, SatD>;
void BM_Panda_PoseStiffness_Evaluate(benchmark::State& s) {
  PandaPoseStiffness::Position::Gains g = panda_stiffness().gains();
  PandaPoseStiffness::RotationGains rg;
  const Eigen::Quaterniond q_d(Eigen::AngleAxisd(0.2, Vec3(0, 1, 0)).toRotationMatrix() *
                               panda().orientation(panda().workspace(q7s[0])));
  rg.K_R = 30;
  rg.K_W = 2;
  rg.task = s.range(0) == 0 ? ictl::RotationTask::full : ictl::RotationTask::tilt;
  const PandaPoseStiffness law(panda(), g, {Sat(2.7, 3), Sat(2.7, 3), Sat(2.7, 3)},
                               {SatD(1), SatD(1), SatD(1)}, rg, Sat(2.7, 3), SatD(1));
  std::array<PandaPoseStiffness::MeasurementType, kStates> m;
  std::array<PandaPoseStiffness::Reference, kStates> r;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q7s[k];
    m[k].qd = 0.2 * qd7s[k];
    m[k].x = panda().position(panda().workspace(q7s[k]));
    r[k].x = m[k].x + Vec3(0.01, -0.02, 0.005);
    r[k].q_d = q_d;
  }
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.evaluate(m[k], r[k], {})); });
}
BENCHMARK(BM_Panda_PoseStiffness_Evaluate)->Arg(0)->Arg(1);

// The baselines of the comparison (include/ictl/baselines/, docs/comparison.md) on the same states
// and pose targets as the pose law above, one tick each with their published gains: /0 Franka's
// Cartesian impedance, /1 robosuite's OSC, /2 libfranka's joint impedance (q_d 0.01 rad off),
// /3 the CRISP-style clip layer; /4 the pose stiffness law behind the Franka robot interface
// (RateLimited on the command without gravity, the 100 Hz low-pass, limitRate, the events).
void BM_Panda_Baseline_Tick(benchmark::State& s) {
  namespace bl = ictl::baselines;
  const Vec7 T = ictl::chains::panda_torque_limits();
  const Vec7 q0 = q7s[0];
  const bl::FrankaCartesianImpedance<Panda> b1(
      panda(), bl::FrankaCartesianImpedance<Panda>::franka_ros(q0, T));
  const bl::OperationalSpaceControl<Panda> b2(panda(),
                                              bl::OperationalSpaceControl<Panda>::robosuite(q0, T));
  const bl::JointImpedance<Panda> b3(panda(), bl::JointImpedance<Panda>::libfranka());
  const bl::ClipLayer<Panda> b4(panda(), bl::ClipLayer<Panda>::crisp(q0, T));
  PandaPoseStiffness::RotationGains rg;
  rg.K_R = 30;
  rg.K_W = 2;
  const PandaPoseStiffness law(panda(), panda_stiffness().gains(),
                               {Sat(2.7, 3), Sat(2.7, 3), Sat(2.7, 3)}, {SatD(1), SatD(1), SatD(1)},
                               rg, Sat(2.7, 3), SatD(1));
  using Sent = ictl::GravityByRobot<PandaPoseStiffness, Panda>;
  using Limited = ictl::RateLimited<Sent>;
  ictl::RobotInterfaceSettings<double, 7> rs;
  rs.limit_rate = true;
  rs.torque_limits = T;
  const ictl::RobotTorqueInterface<Limited, Panda> robot(
      Limited(Sent(law, panda()), Vec7::Constant(1000), 1e-3), panda(), rs);
  const Eigen::Quaterniond q_d(Eigen::AngleAxisd(0.2, Vec3(0, 1, 0)).toRotationMatrix() *
                               panda().orientation(panda().workspace(q7s[0])));
  std::array<PandaPoseStiffness::MeasurementType, kStates> m;
  std::array<PandaPoseStiffness::Reference, kStates> r;
  std::array<bl::JointReference<double, 7>, kStates> rj;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q7s[k];
    m[k].qd = 0.2 * qd7s[k];
    m[k].x = panda().position(panda().workspace(q7s[k]));
    r[k].x = m[k].x + Vec3(0.01, -0.02, 0.005);
    r[k].q_d = q_d;
    rj[k].q_d = q7s[k] + Vec7::Constant(0.01);
  }
  auto s1 = b1.initial_state(m[0]);
  Vec7 s3 = Vec7::Zero(), s4 = Vec7::Zero();
  auto s5 = robot.initial_state(m[0]);
  switch (s.range(0)) {
    case 0:
      timed(s, [&](int k) { benchmark::DoNotOptimize(ictl::step(b1, m[k], r[k], s1, 1e-3)); });
      break;
    case 1:
      timed(s, [&](int k) { benchmark::DoNotOptimize(b2.evaluate(m[k], r[k], {})); });
      break;
    case 2:
      timed(s, [&](int k) { benchmark::DoNotOptimize(ictl::step(b3, m[k], rj[k], s3, 1e-3)); });
      break;
    case 3:
      timed(s, [&](int k) { benchmark::DoNotOptimize(ictl::step(b4, m[k], r[k], s4, 1e-3)); });
      break;
    default:
      timed(s, [&](int k) { benchmark::DoNotOptimize(ictl::step(robot, m[k], r[k], s5, 1e-3)); });
  }
}
BENCHMARK(BM_Panda_Baseline_Tick)->DenseRange(0, 4);

// The adaptive law's whole evaluation on the Panda (the tool offset and the 70 inertial parameters
// adapted, qdd filtered, the posture term on): on the position (m = 3) and on the pose (m = 6),
// the same states, 1 cm and 0.2 rad off, 5 N on the tool.
template <class Law>
void adaptive_on_the_panda(benchmark::State& s) {
  const PandaK& p = panda_tool();
  typename Law::Gains g;
  g.M_d.setConstant(2);
  g.B_d.setConstant(50);
  g.K_d.setConstant(150);
  g.K_D.setConstant(400);
  g.Gamma_d.setConstant(0.05);
  g.Gamma_k.setConstant(1);
  g.Lambda_k.setConstant(50);
  g.lambda = 10;
  g.lambda_a = 1.0 / 60;
  typename Law::Options o = Law::Options::unclipped();
  o.posture = q7s[0];
  o.posture_stiffness.setConstant(20);
  o.posture_damping.setConstant(5);
  if constexpr (Law::K > 0) {
    g.rotation.M_d = 0.2;
    g.rotation.B_d = 3;
    g.rotation.K_d = 10;
    g.rotation.K_P = 5;
    g.rotation.K_D = 2;
  }
  const Law law(p, ictl::PdPotential<double, 3>(Vec3::Constant(3000)), g,
                PandaK::DynParams(0.9 * p.dynamic_parameters()),
                PandaK::KinParams(p.kinematic_parameters() + Vec3(0.01, -0.01, 0.02)), o);
  std::array<typename Law::MeasurementType, kStates> m;
  std::array<typename Law::Reference, kStates> r;
  std::array<typename Law::State, kStates> st;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q7s[k];
    m[k].qd = 0.2 * qd7s[k];
    const auto w = p.workspace(q7s[k]);
    m[k].x = p.position(w);
    m[k].fe = Vec3(0, 0, 5);
    r[k].x = m[k].x + Vec3(0.01, -0.02, 0.005);
    if constexpr (Law::K > 0) {
      r[k].q_d = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vec3(0, 1, 0)).toRotationMatrix() *
                                    p.orientation(w));
    }
    st[k] = law.initial_state(m[k]);
  }
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.evaluate(m[k], r[k], st[k])); });
}
void BM_Panda_AdaptiveImpedance_Evaluate(benchmark::State& s) {
  adaptive_on_the_panda<ictl::AdaptiveImpedanceController<PandaK>>(s);
}
void BM_Panda_PoseImpedance_Evaluate(benchmark::State& s) {
  adaptive_on_the_panda<ictl::AdaptivePoseImpedanceController<PandaK>>(s);
}
BENCHMARK(BM_Panda_AdaptiveImpedance_Evaluate);
BENCHMARK(BM_Panda_PoseImpedance_Evaluate);

// --- Peers on the Panda
// ---------------------------------------------------------------------------

#ifdef ICTL_BENCH_HAVE_KDL_PARSER
struct KdlPanda {
  KDL::Chain chain;
  KdlPanda() {
    KDL::Tree tree;
    if (!kdl_parser::treeFromFile(model_file("urdf", "panda.urdf"), tree) ||
        !tree.getChain("panda_link0", "panda_link8", chain)) {
      std::fprintf(stderr, "ictl_bench: KDL cannot read the Panda\n");
      std::exit(1);
    }
  }
};
KDL::Chain& kdl_chain() {
  static KdlPanda p;
  return p.chain;
}
KDL::JntArray jnt(const Vec7& v) {
  KDL::JntArray a(7);
  a.data = v;
  return a;
}
void BM_Panda_PositionJacobian_KDL(benchmark::State& s) {
  KDL::ChainFkSolverPos_recursive fk(kdl_chain());
  KDL::ChainJntToJacSolver jac(kdl_chain());
  std::array<KDL::JntArray, kStates> q;
  for (int k = 0; k < kStates; ++k) {
    q[k] = jnt(q7s[k]);
  }
  KDL::Frame F;
  KDL::Jacobian J(7);
  timed(s, [&](int k) {
    fk.JntToCart(q[k], F);
    jac.JntToJac(q[k], J);
    benchmark::DoNotOptimize(F);
    benchmark::DoNotOptimize(J.data);
  });
}
void BM_Panda_InverseDynamics_KDL(benchmark::State& s) {
  KDL::ChainIdSolver_RNE rne(kdl_chain(), KDL::Vector(0, 0, -9.81));
  std::array<KDL::JntArray, kStates> q, qd, qdd;
  for (int k = 0; k < kStates; ++k) {
    q[k] = jnt(q7s[k]);
    qd[k] = jnt(qd7s[k]);
    qdd[k] = jnt(qdd7s[k]);
  }
  KDL::JntArray tau(7);
  const KDL::Wrenches none(kdl_chain().getNrOfSegments(), KDL::Wrench::Zero());
  timed(s, [&](int k) {
    rne.CartToJnt(q[k], qd[k], qdd[k], none, tau);
    benchmark::DoNotOptimize(tau.data);
  });
}
template <int Which>  // 0: M, 1: g, 2: C qd, 3: C qd + g
void BM_Panda_DynParam_KDL(benchmark::State& s) {
  KDL::ChainDynParam dyn(kdl_chain(), KDL::Vector(0, 0, -9.81));
  std::array<KDL::JntArray, kStates> q, qd;
  for (int k = 0; k < kStates; ++k) {
    q[k] = jnt(q7s[k]);
    qd[k] = jnt(qd7s[k]);
  }
  KDL::JntSpaceInertiaMatrix M(7);
  KDL::JntArray g(7), c(7);
  timed(s, [&](int k) {
    if constexpr (Which == 0) {
      dyn.JntToMass(q[k], M);
      benchmark::DoNotOptimize(M.data);
    } else if constexpr (Which == 1) {
      dyn.JntToGravity(q[k], g);
      benchmark::DoNotOptimize(g.data);
    } else if constexpr (Which == 2) {
      dyn.JntToCoriolis(q[k], qd[k], c);
      benchmark::DoNotOptimize(c.data);
    } else {
      dyn.JntToCoriolis(q[k], qd[k], c);
      dyn.JntToGravity(q[k], g);
      benchmark::DoNotOptimize(c.data);
      benchmark::DoNotOptimize(g.data);
    }
  });
}
BENCHMARK(BM_Panda_PositionJacobian_KDL);
BENCHMARK(BM_Panda_InverseDynamics_KDL);
BENCHMARK_TEMPLATE(BM_Panda_DynParam_KDL, 0)->Name("BM_Panda_M_KDL");
BENCHMARK_TEMPLATE(BM_Panda_DynParam_KDL, 1)->Name("BM_Panda_g_KDL");
BENCHMARK_TEMPLATE(BM_Panda_DynParam_KDL, 2)->Name("BM_Panda_Cqd_KDL");
BENCHMARK_TEMPLATE(BM_Panda_DynParam_KDL, 3)->Name("BM_Panda_Bias_KDL");
#endif

#ifdef ICTL_BENCH_HAVE_MUJOCO
const ictl::mujoco::Model& mj_panda() {
  static const ictl::mujoco::Model m =
      ictl::mujoco::Model::from_file(model_file("mjcf", "panda.xml"));
  return m;
}
void set_state(const mjModel* m, mjData* d, int k, bool velocity, bool acceleration) {
  for (int i = 0; i < 7; ++i) {
    d->qpos[i] = q7s[k](i);
    d->qvel[i] = velocity ? qd7s[k](i) : 0.0;
    d->qacc[i] = acceleration ? qdd7s[k](i) : 0.0;
  }
  static_cast<void>(m);
}
// The calls of mj_forward's pipeline that the quantity needs, on one mjData.
void BM_Panda_PositionJacobian_MuJoCo(benchmark::State& s) {
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  const int site = mj_name2id(m, mjOBJ_SITE, "flange");
  double jac[21];
  timed(s, [&](int k) {
    set_state(m, d, k, false, false);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jac, nullptr, site);
    benchmark::DoNotOptimize(d->site_xpos[0]);
    benchmark::DoNotOptimize(jac[0]);
  });
}
void BM_Panda_InverseDynamics_MuJoCo(benchmark::State& s) {
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  double tau[7];
  timed(s, [&](int k) {
    set_state(m, d, k, true, true);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, tau);
    benchmark::DoNotOptimize(tau[0]);
  });
}
void BM_Panda_M_MuJoCo(benchmark::State& s) {
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  double M[49];
  timed(s, [&](int k) {
    set_state(m, d, k, false, false);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, M, d->qM);
    benchmark::DoNotOptimize(M[0]);
  });
}
void BM_Panda_Bias_MuJoCo(benchmark::State& s) {  // C qd + g: qfrc_bias
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  double bias[7];
  timed(s, [&](int k) {
    set_state(m, d, k, true, false);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, bias);
    benchmark::DoNotOptimize(bias[0]);
  });
}
void BM_Panda_g_MuJoCo(benchmark::State& s) {  // the bias at rest
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  double g[7];
  timed(s, [&](int k) {
    set_state(m, d, k, false, false);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, g);
    benchmark::DoNotOptimize(g[0]);
  });
}
BENCHMARK(BM_Panda_PositionJacobian_MuJoCo);
BENCHMARK(BM_Panda_InverseDynamics_MuJoCo);
BENCHMARK(BM_Panda_M_MuJoCo);
BENCHMARK(BM_Panda_g_MuJoCo);
BENCHMARK(BM_Panda_Bias_MuJoCo);
#endif

// --- The chain against the closed forms, and both laws on the ROTRADI chain ----------------------

const auto q3s = random_vectors<3>(31, 2.5);
const auto qd3s = random_vectors<3>(32, 2.0);
using Chain3 = ictl::ChainModel<double, 3>;
const Chain3& rotradi_chain() {
  static const Chain3 c(ictl::chains::rotradi());
  return c;
}
template <class Model>
void BM_Robot3_MCg_Of(benchmark::State& s, const Model& model) {
  timed(s, [&](int k) {
    const auto w = model.workspace(q3s[k]);
    benchmark::DoNotOptimize(model.inertia(w));
    benchmark::DoNotOptimize(model.coriolis(w, qd3s[k]));
    benchmark::DoNotOptimize(model.gravity(w));
  });
}
void BM_Rotradi_MCg_ClosedForm(benchmark::State& s) {
  static const ictl::Rotradi<> r;
  BM_Robot3_MCg_Of(s, r);
}
void BM_Rotradi_MCg_Chain(benchmark::State& s) { BM_Robot3_MCg_Of(s, rotradi_chain()); }
BENCHMARK(BM_Rotradi_MCg_ClosedForm);
BENCHMARK(BM_Rotradi_MCg_Chain);

template <class Model>
void BM_Rotradi_Stiffness_Of(benchmark::State& s, const Model& model) {
  using Law = ictl::SaturatingStiffnessController<Model, Sat, SatD>;
  typename Law::Gains g;
  g.K_P = Vec3(10550, 10550, 1250);
  g.K_D = Vec3(100, 100, 370);
  g.T = Vec3(50, 150, 15);
  g.rule = ictl::DesignRule::remark2;
  const Law law(model, g, {Sat(22.5, 25), Sat(18, 20), Sat(57.15, 63.5)},
                {SatD(3), SatD(3), SatD(32)});
  std::array<typename Law::MeasurementType, kStates> m;
  std::array<typename Law::Reference, kStates> r;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q3s[k];
    m[k].qd = 0.2 * qd3s[k];
    m[k].x = model.position(model.workspace(q3s[k]));
    r[k].x = m[k].x + Vec3(0.01, -0.02, 0.005);
  }
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.evaluate(m[k], r[k], {})); });
}
void BM_Rotradi_Stiffness_ClosedForm(benchmark::State& s) {
  static const ictl::Rotradi<> r;
  BM_Rotradi_Stiffness_Of(s, r);
}
void BM_Rotradi_Stiffness_Chain(benchmark::State& s) {
  BM_Rotradi_Stiffness_Of(s, rotradi_chain());
}
BENCHMARK(BM_Rotradi_Stiffness_ClosedForm);
BENCHMARK(BM_Rotradi_Stiffness_Chain);

// The adaptive law in full on the ROTRADI chain (N = M = 3; the tool length and 30 body
// parameters adapted).
void BM_Rotradi_Chain_AdaptiveImpedance_Evaluate(benchmark::State& s) {
  using ChainK = ictl::ChainModel<double, 3, 3, 1>;
  static const ChainK c(ictl::chains::rotradi(), Eigen::Matrix3d::Identity(),
                        {ictl::UncertainTranslation{"tool", Vec3(0, 0, -1)}});
  using Law = ictl::AdaptiveImpedanceController<ChainK>;
  Law::Gains g;
  g.M_d.setConstant(2);
  g.B_d.setConstant(50);
  g.K_d.setConstant(150);
  g.K_D.setConstant(400);
  g.Gamma_d.setConstant(0.01);
  g.Gamma_k.setConstant(2);
  g.Lambda_k.setConstant(50);
  g.lambda = 10;
  g.lambda_a = 1.0 / 60;
  const Law law(c, ictl::PdPotential<double, 3>(Vec3::Constant(3000)), g,
                ChainK::DynParams(0.8 * c.dynamic_parameters()), ChainK::KinParams(0.35),
                Law::Options::unclipped());
  std::array<Law::MeasurementType, kStates> m;
  std::array<Law::State, kStates> st;
  Law::Reference r;
  for (int k = 0; k < kStates; ++k) {
    m[k].q = q3s[k];
    m[k].qd = 0.2 * qd3s[k];
    m[k].x = c.position(c.workspace(q3s[k]));
    st[k] = law.initial_state(m[k]);
  }
  r.x = m[0].x;
  timed(s, [&](int k) { benchmark::DoNotOptimize(law.evaluate(m[k], r, st[k])); });
}
BENCHMARK(BM_Rotradi_Chain_AdaptiveImpedance_Evaluate);

// --- Cost against N: generated chains ------------------------------------------------------------

// A chain of N revolute joints with random axes, placements and physical bodies (fixed seed).
ictl::ChainDescription generated(int n) {
  std::mt19937 gen(100 + n);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 0.3), m(0.5, 5), l(0.01, 0.1);
  ictl::ChainDescription d;
  d.name = "generated";
  for (int k = 0; k < n; ++k) {
    ictl::ChainJoint j;
    j.name = "j" + std::to_string(k);
    j.rotation = Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized().toRotationMatrix();
    j.translation = Vec3(u(gen), u(gen), u(gen)).normalized() * pos(gen);
    j.axis = Vec3(u(gen), u(gen), u(gen)).normalized();
    ictl::ChainBody b;
    b.name = "b" + std::to_string(k);
    b.mass = m(gen);
    b.com = 0.1 * Vec3(u(gen), u(gen), u(gen));
    const double l1 = l(gen), l2 = l(gen);
    const double l3 = std::abs(l1 - l2) + (l1 + l2 - std::abs(l1 - l2)) * 0.5 * (1 + u(gen));
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized().toRotationMatrix();
    b.inertia = R * Vec3(l1, l2, l3).asDiagonal() * R.transpose();
    d.joints.push_back(j);
    d.bodies.push_back(b);
  }
  d.tool = Vec3(0, 0, 0.1);
  return d;
}
template <int N, int Which>  // 0: inverse dynamics, 1: M, 2: dynamic regressor
void BM_ChainScaling(benchmark::State& s) {
  static const ictl::ChainModel<double, N> c(generated(N));
  const auto q = random_vectors<N>(40 + N, 2.5), qd = random_vectors<N>(50 + N, 2.0),
             qdd = random_vectors<N>(60 + N, 10.0);
  timed(s, [&](int k) {
    const auto w = c.workspace(q[k]);
    if constexpr (Which == 0) {
      benchmark::DoNotOptimize(c.inverse_dynamics(w, qd[k], qdd[k]));
    } else if constexpr (Which == 1) {
      benchmark::DoNotOptimize(c.inertia(w));
    } else {
      benchmark::DoNotOptimize(c.dynamic_regressor(w, qd[k], qdd[k]));
    }
  });
}
#define ICTL_SCALING(N)                                                                   \
  BENCHMARK_TEMPLATE(BM_ChainScaling, N, 0)->Name("BM_ChainScaling_InverseDynamics/" #N); \
  BENCHMARK_TEMPLATE(BM_ChainScaling, N, 1)->Name("BM_ChainScaling_M/" #N);               \
  BENCHMARK_TEMPLATE(BM_ChainScaling, N, 2)->Name("BM_ChainScaling_DynamicRegressor/" #N)
ICTL_SCALING(2);
ICTL_SCALING(3);
ICTL_SCALING(6);
ICTL_SCALING(7);
ICTL_SCALING(12);
#undef ICTL_SCALING

[[noreturn]] void disagree(const char* what, double error) {
  std::fprintf(stderr, "ictl_bench: %s disagrees with the chain (error %.3g); nothing timed\n",
               what, error);
  std::exit(1);
}

template <class A, class B>
double rel(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

}  // namespace

namespace ictl_bench {

// Every peer of the chain agrees on the benchmarked states before anything is timed.
void check_chain_peers() {
  double e = 0;
#ifdef ICTL_BENCH_HAVE_KDL_PARSER
  KDL::ChainDynParam dyn(kdl_chain(), KDL::Vector(0, 0, -9.81));
  KDL::ChainIdSolver_RNE rne(kdl_chain(), KDL::Vector(0, 0, -9.81));
  KDL::ChainFkSolverPos_recursive fk(kdl_chain());
  KDL::ChainJntToJacSolver jacs(kdl_chain());
  const KDL::Wrenches none(kdl_chain().getNrOfSegments(), KDL::Wrench::Zero());
  for (int k = 0; k < kStates; ++k) {
    const KDL::JntArray q = jnt(q7s[k]), qd = jnt(qd7s[k]), qdd = jnt(qdd7s[k]);
    KDL::JntSpaceInertiaMatrix M(7);
    KDL::JntArray g(7), c(7), tau(7);
    dyn.JntToMass(q, M);
    dyn.JntToGravity(q, g);
    dyn.JntToCoriolis(q, qd, c);
    rne.CartToJnt(q, qd, qdd, none, tau);
    KDL::Frame F;
    fk.JntToCart(q, F);
    KDL::Jacobian J(7);
    jacs.JntToJac(q, J);
    const auto w = panda().workspace(q7s[k]);
    e = std::max({e, rel(panda().inertia(w), M.data), rel(panda().gravity(w), g.data),
                  rel(panda().coriolis(w, qd7s[k]), c.data),
                  rel(panda().inverse_dynamics(w, qd7s[k], qdd7s[k]), tau.data),
                  rel(panda().position(w), Vec3(F.p.x(), F.p.y(), F.p.z())),
                  rel(panda().jacobian(w), Eigen::Matrix<double, 3, 7>(J.data.topRows<3>()))});
  }
  if (e > 1e-10) {
    disagree("Orocos KDL on the Panda", e);
  }
  std::printf("peers agree: KDL on the Panda to %.2g\n", e);
#endif
#ifdef ICTL_BENCH_HAVE_MUJOCO
  e = 0;
  const mjModel* m = mj_panda().model();
  mjData* d = mj_panda().data();
  const int site = mj_name2id(m, mjOBJ_SITE, "flange");
  for (int k = 0; k < kStates; ++k) {
    set_state(m, d, k, true, true);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_crb(m, d);
    Vec7 tau, bias;
    mj_rne(m, d, 1, tau.data());
    mj_rne(m, d, 0, bias.data());
    Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M;
    mj_fullM(m, M.data(), d->qM);
    Eigen::Matrix<double, 3, 7, Eigen::RowMajor> jac;
    mj_jacSite(m, d, jac.data(), nullptr, site);
    const auto w = panda().workspace(q7s[k]);
    e = std::max({e, rel(panda().inverse_dynamics(w, qd7s[k], qdd7s[k]), tau),
                  rel(Vec7(panda().coriolis(w, qd7s[k]) + panda().gravity(w)), bias),
                  rel(panda().inertia(w), Eigen::Matrix<double, 7, 7>(M)),
                  rel(panda().jacobian(w), Eigen::Matrix<double, 3, 7>(jac)),
                  rel(panda().position(w), Vec3(Eigen::Map<const Vec3>(d->site_xpos + 3 * site)))});
  }
  if (e > 1e-10) {
    disagree("MuJoCo on the Panda", e);
  }
  std::printf("peers agree: MuJoCo on the Panda to %.2g\n", e);
#endif
  e = 0;  // the chain against the closed form it replaces
  static const ictl::Rotradi<> r;
  for (int k = 0; k < kStates; ++k) {
    const auto w = rotradi_chain().workspace(q3s[k]);
    const auto t = r.workspace(q3s[k]);
    e = std::max({e, rel(rotradi_chain().inertia(w), r.inertia(t)),
                  rel(rotradi_chain().coriolis(w, qd3s[k]), r.coriolis(t, qd3s[k])),
                  rel(rotradi_chain().gravity(w), r.gravity(t))});
  }
  if (e > 1e-12) {
    disagree("the closed-form ROTRADI", e);
  }
  std::printf("peers agree: the ROTRADI chain and its closed form to %.2g\n", e);
}

}  // namespace ictl_bench
