// ictl_tune: the torque envelope of the saturating stiffness law of [SS] for a robot: the largest
// saturation bounds M_P, M_D that keep |u_i| < T_i guaranteed ((19) with (22) or (24)), the margin
// per joint they leave, and the static accuracy they give against the robot's Coulomb friction.
// No control math lives here: ictl::stiffness_envelope and the controller's static_accuracy do it.
//
//   ictl_tune rotradi | scara                       the papers' robots, the paper's T and bounds
//   ictl_tune --urdf FILE BASE TIP --limits T1,..,Tn  any URDF arm (3-7 joints), its chain's bounds
//   ictl_tune --mjcf FILE BASE TIP --limits T1,..,Tn  likewise from MJCF
//   options: --form sp-sd|spd  --weights W1,W2,W3  --split RHO  --margin EPS  --null-bound B_N
//            --kp K1,K2,K3  --q Q1,..,Qn (the configuration of the static accuracy)
//            --period T  --kd K1,K2,K3  --null-damping K_N  --armature JOINT=A,...  (the
//            sampled-loop check of the damping at the loop's period, on the arm with its rotor
//            inertias)
//            --rotation-bound B --rotation-split RHO  (the pose law: B = M_R + M_W [N m] taken
//            from every revolute joint's headroom, the position part's envelope against the rest)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/controllers/stiffness_design.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#ifdef ICTL_TUNE_HAVE_URDF
#include "ictl/urdf/load.hpp"
#endif
#ifdef ICTL_TUNE_HAVE_MUJOCO
#include "ictl/mujoco/load.hpp"
#endif

namespace {

constexpr const char* kUsage = R"(usage: ictl_tune rotradi | scara [OPTION...]
       ictl_tune --urdf FILE BASE TIP --limits T1,...,Tn [OPTION...]
       ictl_tune --mjcf FILE BASE TIP --limits T1,...,Tn [OPTION...]

  --form sp-sd|spd      the law's form (default sp-sd): (22) or (24)
  --weights W1,W2,W3    relative size of the bounds along x, y, z (default 1,1,1)
  --split RHO           SP-SD: the share of M_D in M_P + M_D, in [0, 1) (default 0.3)
  --margin EPS          relative margin left to the bound of (19), in (0, 1) (default 0.01)
  --null-bound B_N      a redundant arm's null-space torque bound [N m] (default 0: its
                        self-motion is then left undamped, and the output says so)
  --limits T1,...,Tn    actuator limits [N m or N] (the papers' robots: the paper's)
  --kp K1,K2,K3         K_P for the static accuracy (default 1000,1000,1000)
  --q Q1,...,Qn         the configuration of the static accuracy (default: the middle of the
                        limits, zero where there are none)
  --period T            the loop period [s]: check the sampled loop of K_D and the null-space
                        damping on this arm (smooth, chatters or unstable; the largest values)
  --kd K1,K2,K3         K_D for that check (default 100,100,100)
  --null-damping K_N    a redundant arm's null-space damping for that check (default 0; needs
                        --null-bound)
  --armature J=A,...    rotor inertias [kg m^2] of the joints named (URDF has no field for them)
  --rotation-bound B    the pose law (a chain): M_R + M_W = B [N m] for the tool's orientation,
                        budgeted on every revolute joint; the position envelope is then made
                        against T - B (default: the position law alone)
  --rotation-split RHO  the share of M_W in B, in [0, 1) (default 0.3)
)";

[[noreturn]] void usage(const std::string& msg) {
  std::cerr << "ictl_tune: " << msg << "\n" << kUsage;
  std::exit(2);
}

std::vector<double> numbers(const std::string& flag, const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    v.push_back(std::strtod(item.c_str(), &end));
    if (end == item.c_str() || *end != '\0') {
      usage(flag + " needs comma-separated numbers");
    }
  }
  return v;
}

struct Options {
  std::string robot, file, base, tip, loader;
  ictl::StiffnessForm form = ictl::StiffnessForm::sp_sd;
  std::vector<double> weights{1, 1, 1}, limits, kp{1000, 1000, 1000}, kd{100, 100, 100}, q;
  std::vector<std::pair<std::string, double>> armature;
  double period = 0, null_damping = 0;
  double split = ictl::default_envelope_split<double>();
  double margin = ictl::default_envelope_margin<double>();
  double null_bound = 0;
  double rotation_bound = -1;  // < 0: the position law alone
  double rotation_split = ictl::default_envelope_split<double>();
};

template <int N>
Eigen::Matrix<double, N, 1> vec(const std::vector<double>& v, const char* what) {
  if (static_cast<int>(v.size()) != N) {
    usage(std::string(what) + " needs " + std::to_string(N) + " values");
  }
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

// The envelope for a model with bounds B_g, B_J, and its static accuracy at q.
template <class Model>
void tune(const Model& model, const Options& o, const Eigen::Matrix<double, Model::kDof, 1>& T,
          const Eigen::Matrix<double, Model::kDof, 1>& q, const std::string& bounds_note) {
  constexpr int N = Model::kDof;
  using Vec3 = Eigen::Vector3d;
  const auto& Bg = model.gravity_bound();
  const auto& BJ = model.jacobian_bound();
  const Eigen::IOFormat row(5, Eigen::DontAlignCols, ", ", ", ");
  std::cout << "B_g = (" << Bg.transpose().format(row) << "), B_J = (" << BJ.transpose().format(row)
            << ")" << bounds_note << "\nT = (" << T.transpose().format(row) << ")\n";
  const Vec3 w = vec<3>(o.weights, "--weights"), split = Vec3::Constant(o.split);
  const auto e = [&] {
    if constexpr (ictl::detail::has_prismatic_joints<Model>::value) {
      if (o.rotation_bound >= 0) {
        const auto p = ictl::pose_stiffness_envelope<double, N, 3>(
            T, Bg, BJ, model.prismatic_joints(), o.form, w, split, o.rotation_bound,
            o.rotation_split, o.margin, o.null_bound);
        std::cout << "pose envelope: " << p.report() << "\n";
        return p.position;
      }
    }
    if (o.rotation_bound >= 0) {
      usage("--rotation-bound needs a chain (--urdf or --mjcf): the papers' robots have no pose");
    }
    auto r =
        ictl::stiffness_envelope<double, N, 3>(T, Bg, BJ, o.form, w, split, o.margin, o.null_bound);
    std::cout << "envelope: " << r.report() << "\n";
    return r;
  }();
  using Sat = ictl::LinearTanhSaturation<double>;
  using SatD = ictl::HardSaturation<double>;
  using Law = ictl::SaturatingStiffnessController<Model, Sat, SatD>;
  typename Law::Gains g;
  g.form = o.form;
  g.K_P = vec<3>(o.kp, "--kp");
  g.K_D = vec<3>(o.kd, "--kd");  // the static accuracy does not depend on K_D
  g.T = T;
  if (o.null_bound > 0) {
    g.null_damping = o.null_damping > 0 ? o.null_damping : 1;
    g.null_bound = o.null_bound;
  } else if (o.null_damping > 0) {
    usage("--null-damping needs --null-bound");
  }
  auto sat = [](double M) { return Sat(0.9 * M, M); };
  const Vec3 MD = e.M_D.cwiseMax(1e-9);  // SPD has no sigma_D; any positive bound stands in
  const Law law(model, g, {sat(e.M_P(0)), sat(e.M_P(1)), sat(e.M_P(2))},
                {SatD(MD(0)), SatD(MD(1)), SatD(MD(2))});
  std::cout << "at q = (" << q.transpose().format(row) << "), K_P = ("
            << g.K_P.transpose().format(row)
            << "), L_P = 0.9 M_P: " << law.static_accuracy(q).report() << "\n";
  if (o.period > 0) {
    if constexpr (ictl::detail::has_inertia<Model>::value) {
      typename Law::Gains h = g;
      h.null_damping = o.null_bound > 0 ? o.null_damping : 0;
      h.null_bound = h.null_damping > 0 ? o.null_bound : 0;
      h.loop_period = o.period;
      try {
        const Law sampled(model, h, {sat(e.M_P(0)), sat(e.M_P(1)), sat(e.M_P(2))},
                          {SatD(MD(0)), SatD(MD(1)), SatD(MD(2))});
        std::cout << "sampled loop, K_D = (" << h.K_D.transpose().format(row)
                  << "), null_damping = " << h.null_damping << ", "
                  << sampled.sampled_loop().report() << "\n";
      } catch (const std::invalid_argument& err) {
        std::cout << "sampled loop: REJECTED: " << err.what() << "\n";
      }
    }
  }
}

template <int N>
void tune_chain(const ictl::ChainDescription& d, const Options& o) {
  const ictl::ChainModel<double, N> model(ictl::with_armature(d, o.armature));
  Eigen::Matrix<double, N, 1> q;
  if (o.q.empty()) {
    for (int i = 0; i < N; ++i) {
      const double lo = model.lower_limits()(i), hi = model.upper_limits()(i);
      q(i) = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
    }
  } else {
    q = vec<N>(o.q, "--q");
  }
  const auto sampled = model.sampled_bounds(100000, 1);
  const Eigen::IOFormat row(5, Eigen::DontAlignCols, ", ", ", ");
  std::ostringstream note;
  note << "\n  certified from the chain; largest at 10^5 configurations within the limits: |g| ("
       << sampled.gravity.transpose().format(row) << "), ||J_i|| ("
       << sampled.jacobian.transpose().format(row) << ")";
  tune(model, o, vec<N>(o.limits, "--limits"), q, note.str());
}

void tune_description(const ictl::ChainDescription& raw, const Options& o) {
  const ictl::ChainDescription d = ictl::normalize(raw);
  std::cout << d.name << ": " << d.joints.size() << " moving joints\n";
  switch (d.joints.size()) {
    case 3:
      return tune_chain<3>(d, o);
    case 4:
      return tune_chain<4>(d, o);
    case 5:
      return tune_chain<5>(d, o);
    case 6:
      return tune_chain<6>(d, o);
    case 7:
      return tune_chain<7>(d, o);
    default:
      usage("a 3-D position task needs a chain of 3 to 7 moving joints");
  }
}

}  // namespace

int main(int argc, char** argv) try {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage(a + " needs a value");
      }
      return argv[++i];
    };
    if (a == "--urdf" || a == "--mjcf") {
      o.loader = a.substr(2);
      o.file = value();
      o.base = value();
      o.tip = value();
    } else if (a == "--form") {
      const std::string f = value();
      if (f != "sp-sd" && f != "spd") {
        usage("--form is sp-sd or spd");
      }
      o.form = f == "spd" ? ictl::StiffnessForm::spd : ictl::StiffnessForm::sp_sd;
    } else if (a == "--weights") {
      o.weights = numbers(a, value());
    } else if (a == "--split") {
      o.split = numbers(a, value()).at(0);
    } else if (a == "--margin") {
      o.margin = numbers(a, value()).at(0);
    } else if (a == "--null-bound") {
      o.null_bound = numbers(a, value()).at(0);
    } else if (a == "--limits") {
      o.limits = numbers(a, value());
    } else if (a == "--kp") {
      o.kp = numbers(a, value());
    } else if (a == "--q") {
      o.q = numbers(a, value());
    } else if (a == "--period") {
      o.period = numbers(a, value()).at(0);
    } else if (a == "--kd") {
      o.kd = numbers(a, value());
    } else if (a == "--null-damping") {
      o.null_damping = numbers(a, value()).at(0);
    } else if (a == "--rotation-bound") {
      o.rotation_bound = numbers(a, value()).at(0);
      if (!(o.rotation_bound >= 0)) {
        usage("--rotation-bound needs a value >= 0");
      }
    } else if (a == "--rotation-split") {
      o.rotation_split = numbers(a, value()).at(0);
    } else if (a == "--armature") {
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos) {
          usage("--armature needs JOINT=VALUE pairs");
        }
        o.armature.emplace_back(item.substr(0, eq), numbers(a, item.substr(eq + 1)).at(0));
      }
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      usage("unknown option " + a);
    } else {
      o.robot = a;
    }
  }
  if (o.robot == "rotradi" || o.robot == "scara") {
    const bool rot = o.robot == "rotradi";
    if (o.limits.empty()) {
      o.limits = rot ? std::vector<double>{50, 150, 15} : std::vector<double>{150, 15, 130};
    }
    const Eigen::Vector3d q = o.q.empty() ? (rot ? Eigen::Vector3d(-0.0873, 1.658, -1.658)
                                                 : Eigen::Vector3d(1.939, -1.928, 0.56))
                                          : vec<3>(o.q, "--q");
    const std::string note = " ([SS] Section 5.1)";
    std::cout << o.robot << " ([SS] Section 5.1)\n";
    if (rot) {
      tune(ictl::Rotradi<>(), o, vec<3>(o.limits, "--limits"), q, note);
    } else {
      tune(ictl::Scara<>(), o, vec<3>(o.limits, "--limits"), q, note);
    }
    return 0;
  }
  if (o.loader.empty()) {
    usage("give rotradi, scara, --urdf or --mjcf");
  }
#ifdef ICTL_TUNE_HAVE_URDF
  if (o.loader == "urdf") {
    tune_description(ictl::urdf::load_chain(o.file, o.base, o.tip), o);
    return 0;
  }
#endif
#ifdef ICTL_TUNE_HAVE_MUJOCO
  if (o.loader == "mjcf") {
    tune_description(ictl::mujoco::load_chain(o.file, o.base, o.tip), o);
    return 0;
  }
#endif
  usage("this build has no " + o.loader + " support");
} catch (const std::exception& e) {
  std::cerr << "ictl_tune: " << e.what() << "\n";
  return 1;
}
