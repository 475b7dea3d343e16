// Both laws for a user's own loop: constructed from a Model and keyword gains (the C++ validation
// errors surface as ValueError with the same message), one tick per step() call (ictl::step),
// the design check, the static accuracy and the torque-envelope tool.
#include <array>
#include <limits>
#include <optional>
#include <utility>

#include "arm.hpp"
#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/fixed_period.hpp"
#include "ictl/controllers/potentials.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/controllers/stiffness_design.hpp"
#include "ictl/saturation/functions.hpp"
#include "models.hpp"

namespace ictl::python {

namespace {

const char* status_name(ControlStatus s) {
  switch (s) {
    case ControlStatus::ok:
      return "ok";
    case ControlStatus::singular_jacobian:
      return "singular_jacobian";
    case ControlStatus::invalid_measurement:
      return "invalid_measurement";
    case ControlStatus::non_finite:
      return "non_finite";
    case ControlStatus::invalid_period:
      return "invalid_period";
  }
  return "unknown";
}

StiffnessForm form_of(const std::string& f) {
  if (f == "sp-sd") {
    return StiffnessForm::sp_sd;
  }
  if (f == "spd") {
    return StiffnessForm::spd;
  }
  throw py::value_error("form must be 'sp-sd' or 'spd', got '" + f + "'");
}

DesignRule rule_of(const std::string& r) {
  if (r == "sufficient") {
    return DesignRule::sufficient;
  }
  if (r == "remark2") {
    return DesignRule::remark2;
  }
  throw py::value_error("rule must be 'sufficient' or 'remark2', got '" + r + "'");
}

template <int N>
py::dict design_dict(const SaturationDesign<double, N>& d) {
  py::dict r;
  r["headroom"] = to_numpy(d.headroom);
  r["u_M"] = d.u_M;
  r["u_M_remark2"] = d.u_M_remark2;
  r["demand"] = d.demand;
  r["null_bound"] = d.null_bound;
  r["sufficient"] = d.sufficient();
  r["remark2"] = d.remark2();
  r["report"] = d.report();
  return r;
}

// The sampled-loop check (controllers/sampled_loop.hpp) as a dict: a finding per damping gain.
template <int N>
py::dict sampled_dict(const SampledLoopReport<double, N>& r) {
  py::dict d;
  d["period"] = r.period;
  d["stable"] = r.stable();
  d["smooth"] = r.smooth();
  d["report"] = r.report();
  py::list findings;
  for (const auto& f : r.findings) {
    py::dict g;
    g["gain"] = f.gain;
    g["rate"] = f.rate;  // T lambda
    g["joint"] = f.joint + 1;
    g["joint_name"] = f.joint_name;
    g["value"] = f.value;
    g["stable_scale"] = f.stable_scale();
    g["smooth_scale"] = f.smooth_scale();
    g["verdict"] = f.verdict() == SampledVerdict::smooth     ? "smooth"
                   : f.verdict() == SampledVerdict::chatters ? "chatters"
                                                             : "unstable";
    findings.append(g);
  }
  d["findings"] = findings;
  return d;
}

// The rotational half of a tick's reading and reference, for a pose law (rotation= given): q_d is
// then required, and for a position law refused, like the contact moment and w_d, wd_d.
struct PoseArgs {
  py::handle q_d = py::none(), w_d = py::none(), wd_d = py::none(), me = py::none();
};

// Reference and measurement of one tick, from the arguments of step().
template <class Law>
typename Law::MeasurementType measurement(py::handle q, py::handle qd, py::handle x, py::handle fe,
                                          py::handle qdd, const PoseArgs& p) {
  constexpr int N = Law::N, M = Law::M;
  typename Law::MeasurementType m;
  m.q = vec<N>(q, "q");
  m.qd = vec<N>(qd, "qd");
  m.x = vec<M>(x, "x");
  m.fe = vec<M>(fe, "fe", true);
  if (!qdd.is_none()) {
    m.qdd = vec<N>(qdd, "qdd");
  }
  if constexpr (is_pose_law<Law>) {
    if (!p.me.is_none()) {
      m.me = vec<3>(p.me, "me", true);
    }
  } else if (!p.me.is_none()) {
    throw py::value_error("me, the contact moment, is read by a pose law (built with rotation=)");
  }
  return m;
}

template <class Law>
typename Law::Reference reference(py::handle x_d, py::handle xd_d, py::handle xdd_d,
                                  const PoseArgs& p) {
  constexpr int M = Law::M;
  typename Law::Reference r;
  r.x = vec<M>(x_d, "x_d");
  r.xd = vec<M>(xd_d, "xd_d", true);
  r.xdd = vec<M>(xdd_d, "xdd_d", true);
  if constexpr (is_pose_law<Law>) {
    if (p.q_d.is_none()) {
      throw py::value_error("q_d, the target orientation (w, x, y, z), is required by a pose law");
    }
    r.q_d = quaternion(p.q_d, "q_d");
    if (!p.w_d.is_none()) {
      r.w_d = vec<3>(p.w_d, "w_d", true);
    }
    if (!p.wd_d.is_none()) {
      r.wd_d = vec<3>(p.wd_d, "wd_d", true);
    }
  } else if (!p.q_d.is_none() || !p.w_d.is_none() || !p.wd_d.is_none()) {
    throw py::value_error(
        "q_d, w_d and wd_d are the target of a pose law (built with rotation=); this law "
        "controls the tool point only");
  }
  return r;
}

// The rotation= dict of a pose law: exactly the keys named, each a number.
std::map<std::string, double> rotation_args(py::handle rotation, const char* who,
                                            std::initializer_list<const char*> keys) {
  if (!py::isinstance<py::dict>(rotation)) {
    throw py::type_error(std::string(who) + ": rotation must be a dict");
  }
  const auto d = py::reinterpret_borrow<py::dict>(rotation);
  std::map<std::string, double> out;
  std::string names;
  for (const char* k : keys) {
    names += (names.empty() ? "" : ", ") + std::string(k);
  }
  for (auto item : d) {
    const auto key = py::str(item.first).cast<std::string>();
    bool known = false;
    for (const char* k : keys) {
      known = known || key == k;
    }
    if (!known) {
      throw py::value_error(std::string(who) + ": rotation has no parameter '" + key +
                            "' (it takes " + names + ")");
    }
    out[key] = py::cast<double>(item.second);
  }
  for (const char* k : keys) {
    if (out.count(k) == 0) {
      throw py::value_error(std::string(who) + ": rotation['" + k + "'] was not set (it takes " +
                            names + ")");
    }
  }
  return out;
}

// {f(0), ..., f(M-1)}: the saturations need not be default-constructible.
template <int M, class F, std::size_t... I>
auto per_axis_impl(F&& f, std::index_sequence<I...>) {
  return std::array<decltype(f(0)), M>{f(static_cast<int>(I))...};
}
template <int M, class F>
auto per_axis(F&& f) {
  return per_axis_impl<M>(f, std::make_index_sequence<M>{});
}

// --- [SS] -----------------------------------------------------------------------------------

struct StiffnessBase : LawBase {
  virtual py::dict evaluate(py::handle q, py::handle qd, py::handle x, py::handle fe,
                            py::handle x_d, py::handle xd_d, const PoseArgs& p) const = 0;
  virtual py::array_t<double> step(py::handle q, py::handle qd, py::handle x, py::handle fe,
                                   py::handle x_d, py::handle xd_d, const PoseArgs& p) const = 0;
  virtual py::dict design() const = 0;
  virtual py::dict static_accuracy(py::handle q) const = 0;
  virtual py::dict sampled_loop() const = 0;
  virtual py::object rotational_bound() const = 0;
};

template <class Law>
struct StiffnessOf final : StiffnessBase {
  static constexpr int N = Law::N, M = Law::M;
  Law law;
  explicit StiffnessOf(Law l) : law(std::move(l)) {}

  typename Law::Output eval(py::handle q, py::handle qd, py::handle x, py::handle fe,
                            py::handle x_d, py::handle xd_d, const PoseArgs& p) const {
    const auto m = measurement<Law>(q, qd, x, fe, py::none(), p);
    const auto r = reference<Law>(x_d, xd_d, py::float_(0.0), p);
    return law.evaluate(m, r, typename Law::State());  // no state: a tick is an evaluation
  }
  py::dict evaluate(py::handle q, py::handle qd, py::handle x, py::handle fe, py::handle x_d,
                    py::handle xd_d, const PoseArgs& p) const override {
    const auto out = eval(q, qd, x, fe, x_d, xd_d, p);
    py::dict d;
    d["u"] = to_numpy(out.u);
    d["u_x"] = to_numpy(out.u_x);
    d["xbar"] = to_numpy(out.xbar);
    if constexpr (is_pose_law<Law>) {
      d["e_R"] = to_numpy(out.e_R);
      d["m_R"] = to_numpy(out.m_R);
    }
    d["status"] = status_name(out.status);
    return d;
  }
  py::array_t<double> step(py::handle q, py::handle qd, py::handle x, py::handle fe, py::handle x_d,
                           py::handle xd_d, const PoseArgs& p) const override {
    return to_numpy(eval(q, qd, x, fe, x_d, xd_d, p).u);
  }
  py::object rotational_bound() const override {
    if constexpr (is_pose_law<Law>) {
      return py::float_(law.rotational_bound());
    } else {
      return py::none();
    }
  }
  py::dict design() const override { return design_dict(law.design()); }
  py::dict sampled_loop() const override { return sampled_dict(law.sampled_loop()); }
  py::tuple simulate(const ArmRunArgs& a) const override { return simulate_any(law, a); }
  py::dict static_accuracy(py::handle q) const override {
    const auto a = law.static_accuracy(vec<N>(q, "q"));
    py::dict d;
    d["position"] = to_numpy(a.position);
    d["force"] = to_numpy(a.force);
    d["within_tolerance"] = a.within_tolerance();
    d["report"] = a.report();
    return d;
  }
};

std::shared_ptr<StiffnessBase> make_stiffness(const ModelPtr& model, py::handle K_P, py::handle K_D,
                                              py::handle T, py::handle M_P, py::handle M_D,
                                              const std::string& form, const std::string& rule,
                                              double L_ratio, double null_damping,
                                              double posture_stiffness, py::handle posture,
                                              double null_bound, py::handle accuracy_tolerance,
                                              double loop_period, py::handle rotation) {
  using Sat = LinearTanhSaturation<double>;
  using SatD = HardSaturation<double>;
  constexpr const char* who = "ictl.SaturatingStiffness";
  std::shared_ptr<StiffnessBase> made;
  // The position law's gains and saturations, then the law (the pose law's with rotation).
  auto build = [&](const auto& mdl, auto make_law) {
    using Model = std::decay_t<decltype(mdl)>;
    using Position = SaturatingStiffnessController<Model, Sat, SatD>;
    constexpr int N = Position::N, M = Position::M;
    const StiffnessForm f = form_of(form);
    typename Position::Gains g;
    g.form = f;
    g.K_P = vec<M>(K_P, "K_P", true);
    g.K_D = vec<M>(K_D, "K_D", true);
    g.T = vec<N>(T, "T", true);
    g.rule = rule_of(rule);
    g.null_damping = null_damping;
    g.posture_stiffness = posture_stiffness;
    if (!posture.is_none()) {
      g.posture = vec<N>(posture, "posture");
    }
    g.null_bound = null_bound;
    g.accuracy_tolerance = vec<M>(accuracy_tolerance, "accuracy_tolerance", true);
    g.loop_period = loop_period;
    const Vector<double, M> mp = vec<M>(M_P, "M_P", true);
    Vector<double, M> md;
    if (M_D.is_none()) {
      if (f == StiffnessForm::sp_sd) {
        throw py::value_error(
            "ictl.SaturatingStiffness: M_D was not set (the SP-SD form (20) needs it)");
      }
      md = mp;  // unused by SPD (24)
    } else {
      md = vec<M>(M_D, "M_D", true);
    }
    if (!(L_ratio > 0 && L_ratio < 1)) {
      throw py::value_error("ictl.SaturatingStiffness: L_ratio = " + std::to_string(L_ratio) +
                            " must lie in (0, 1) (L_Pj = L_ratio M_Pj)");
    }
    const auto sp = per_axis<M>([&](int j) { return Sat(L_ratio * mp(j), mp(j)); });
    const auto sd = per_axis<M>([&](int j) { return SatD(md(j)); });
    make_law(g, sp, sd);
  };
  if (rotation.is_none()) {
    visit_model<Rotradi<double>, Scara<double>, Chain<3>, Chain<6>, Chain<7>>(
        *model, who, "rotradi, scara or a chain (3, 6 or 7 joints)", [&](const auto& mdl) {
          using Law = SaturatingStiffnessController<std::decay_t<decltype(mdl)>, Sat, SatD>;
          build(mdl, [&](const auto& g, const auto& sp, const auto& sd) {
            made = std::make_shared<StiffnessOf<Law>>(Law(mdl, g, sp, sd));
          });
        });
  } else {
    // "axis" (optional): the 5-row task, the tilt of that tool axis held and its roll free.
    py::dict rot = py::isinstance<py::dict>(rotation)
                       ? py::dict(py::reinterpret_borrow<py::dict>(rotation).attr("copy")())
                       : py::dict();
    py::object axis = py::none();
    if (rot.contains("axis")) {
      axis = rot["axis"];
      PyDict_DelItemString(rot.ptr(), "axis");
    }
    const auto r = rotation_args(py::isinstance<py::dict>(rotation) ? py::handle(rot) : rotation,
                                 who, {"K_R", "K_W", "M_R", "M_W"});
    visit_model<Chain<6>, Chain<7>>(
        *model, "ictl.SaturatingStiffness with rotation=", "a chain of 6 or 7 joints",
        [&](const auto& mdl) {
          using Law = SaturatingPoseStiffnessController<std::decay_t<decltype(mdl)>, Sat, SatD>;
          typename Law::RotationGains rg;
          rg.K_R = r.at("K_R");
          rg.K_W = r.at("K_W");
          if (!axis.is_none()) {
            rg.task = RotationTask::tilt;
            rg.axis = vec<3>(axis, "rotation['axis']");
          }
          const double MR = r.at("M_R"), MW = r.at("M_W");
          if (!(MR > 0) || !std::isfinite(MR) || !(MW > 0) || !std::isfinite(MW)) {
            throw py::value_error(std::string(who) + ": rotation M_R = " + std::to_string(MR) +
                                  " and M_W = " + std::to_string(MW) + " must be > 0 and finite");
          }
          build(mdl, [&](const auto& g, const auto& sp, const auto& sd) {
            made = std::make_shared<StiffnessOf<Law>>(
                Law(mdl, g, sp, sd, rg, Sat(L_ratio * MR, MR), SatD(MW)));
          });
        });
  }
  made->model = model;
  return made;
}

// --- [AI] -----------------------------------------------------------------------------------

struct AdaptiveBase : LawBase {
  virtual py::array_t<double> step(py::handle q, py::handle qd, py::handle x, py::handle fe,
                                   py::handle x_d, py::handle xd_d, py::handle xdd_d, double dt,
                                   py::handle qdd, const PoseArgs& p) = 0;
  virtual py::dict evaluate(py::handle q, py::handle qd, py::handle x, py::handle fe,
                            py::handle x_d, py::handle xd_d, py::handle xdd_d, py::handle qdd,
                            const PoseArgs& p) const = 0;
  virtual void reset() = 0;
  virtual py::object theta_d() const = 0;
  virtual py::object theta_k() const = 0;
  virtual py::object state() const = 0;
  virtual py::dict sampled_loop() const = 0;
};

template <class Law>
struct AdaptiveOf final : AdaptiveBase {
  static constexpr int N = Law::N, M = Law::M;
  Law law;
  std::optional<typename Law::State> s;  // set at the first tick from its measurement
  explicit AdaptiveOf(Law l) : law(std::move(l)) {}

  py::array_t<double> step(py::handle q, py::handle qd, py::handle x, py::handle fe, py::handle x_d,
                           py::handle xd_d, py::handle xdd_d, double dt, py::handle qdd,
                           const PoseArgs& p) override {
    if (!(dt > 0) || !std::isfinite(dt)) {
      throw py::value_error("step: dt = " + std::to_string(dt) + " must be > 0");
    }
    const auto m = measurement<Law>(q, qd, x, fe, qdd, p);
    const auto r = reference<Law>(x_d, xd_d, xdd_d, p);
    if (!s) {
      s = law.initial_state(m);
    }
    return to_numpy(ictl::step(law, m, r, *s, dt).u);
  }
  py::dict evaluate(py::handle q, py::handle qd, py::handle x, py::handle fe, py::handle x_d,
                    py::handle xd_d, py::handle xdd_d, py::handle qdd,
                    const PoseArgs& p) const override {
    const auto m = measurement<Law>(q, qd, x, fe, qdd, p);
    const auto r = reference<Law>(x_d, xd_d, xdd_d, p);
    const auto st = s ? *s : law.initial_state(m);
    const auto out = law.evaluate(m, r, st);
    py::dict d;
    d["u"] = to_numpy(out.u);
    d["xi"] = to_numpy(out.xi);
    d["zeta"] = to_numpy(out.zeta);
    if constexpr (is_pose_law<Law>) {
      d["e_R"] = to_numpy(out.e_R);
      d["xi_R"] = to_numpy(out.xi_R);
      d["zeta_R"] = to_numpy(out.zeta_R);
    }
    d["status"] = status_name(out.status);
    d["inertia_estimate_positive"] = out.inertia_estimate_positive;
    return d;
  }
  void reset() override { s.reset(); }
  py::object theta_d() const override {
    return to_numpy(s ? typename Law::DynParams(s->theta_d_hat()) : law.initial_dynamic_estimate());
  }
  py::object theta_k() const override {
    return to_numpy(s ? typename Law::KinParams(s->theta_k_hat())
                      : law.initial_kinematic_estimate());
  }
  py::object state() const override {
    return s ? py::object(to_numpy(*s)) : py::object(py::none());
  }
  py::dict sampled_loop() const override { return sampled_dict(law.sampled_loop()); }
  py::tuple simulate(const ArmRunArgs& a) const override { return simulate_any(law, a); }
};

struct AdaptiveArgs {
  py::handle K_P, M_d, B_d, K_d, K_D, Gamma_d, Gamma_k, Lambda_k;
  double lambda, lambda_a;
  py::handle theta_d0, theta_k0;
  std::string potential, acceleration;
  py::handle torque_limit, theta_d_min, theta_d_max, theta_k_min, theta_k_max;
  py::handle posture, posture_stiffness, posture_damping;
  double singularity;
  bool drop_indefinite_inertia;
  double loop_period;
  py::handle rotation;  ///< the pose law's rotational gains (None: the position law)
};

template <class Model, class Potential, class Task = PositionTask>
std::shared_ptr<AdaptiveBase> make_adaptive_with(const Model& mdl, const AdaptiveArgs& a) {
  using Law = AdaptiveImpedanceController<Model, Potential, Task>;
  constexpr int M = Law::M, R = Law::R, P = Law::P;
  typename Law::Gains g;
  if constexpr (is_pose_law<Law>) {
    const auto r =
        rotation_args(a.rotation, "ictl.AdaptiveImpedance", {"M_d", "B_d", "K_d", "K_P", "K_D"});
    g.rotation.M_d = r.at("M_d");
    g.rotation.B_d = r.at("B_d");
    g.rotation.K_d = r.at("K_d");
    g.rotation.K_P = r.at("K_P");
    g.rotation.K_D = r.at("K_D");
  }
  g.M_d = vec<M>(a.M_d, "M_d", true);
  g.B_d = vec<M>(a.B_d, "B_d", true);
  g.K_d = vec<M>(a.K_d, "K_d", true);
  g.K_D = vec<M>(a.K_D, "K_D", true);
  g.Gamma_d = vec<P>(a.Gamma_d, "Gamma_d", true);
  g.Gamma_k = vec<R>(a.Gamma_k, "Gamma_k", true);
  g.Lambda_k = vec<M>(a.Lambda_k, "Lambda_k", true);
  g.lambda = a.lambda;
  g.lambda_a = a.lambda_a;
  typename Law::Options o;
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto opt = [](py::handle h, auto& field, const char* name, double fallback) {
    using V = std::decay_t<decltype(field)>;
    field = h.is_none() ? V::Constant(fallback) : V(vec<V::RowsAtCompileTime>(h, name, true));
  };
  // No default: left out, the law rejects it by name (inf is the explicit choice of none).
  opt(a.torque_limit, o.torque_limit, "torque_limit", std::numeric_limits<double>::quiet_NaN());
  opt(a.theta_d_min, o.theta_d_min, "theta_d_min", -inf);
  opt(a.theta_d_max, o.theta_d_max, "theta_d_max", inf);
  opt(a.theta_k_min, o.theta_k_min, "theta_k_min", -inf);
  opt(a.theta_k_max, o.theta_k_max, "theta_k_max", inf);
  opt(a.posture, o.posture, "posture", 0.0);
  opt(a.posture_stiffness, o.posture_stiffness, "posture_stiffness", 0.0);
  opt(a.posture_damping, o.posture_damping, "posture_damping", 0.0);
  o.singularity = a.singularity;
  o.drop_indefinite_inertia = a.drop_indefinite_inertia;
  o.loop_period = a.loop_period;
  AccelerationSource acc = AccelerationSource::filtered;
  if (a.acceleration == "measured") {
    acc = AccelerationSource::measured;
  } else if (a.acceleration != "filtered") {
    throw py::value_error("acceleration must be 'filtered' or 'measured', got '" + a.acceleration +
                          "'");
  }
  return std::make_shared<AdaptiveOf<Law>>(Law(mdl, Potential(vec<M>(a.K_P, "K_P", true)), g,
                                               vec<P>(a.theta_d0, "theta_d0"),
                                               vec<R>(a.theta_k0, "theta_k0"), acc, o));
}

std::shared_ptr<AdaptiveBase> make_adaptive(const ModelPtr& model, const AdaptiveArgs& a) {
  std::shared_ptr<AdaptiveBase> made;
  if (!a.rotation.is_none()) {
    // The pose law: the position rows' potential PD (its argument in docs/theory.md).
    if (a.potential != "pd") {
      throw py::value_error("ictl.AdaptiveImpedance with rotation=: potential must be 'pd', got '" +
                            a.potential + "'");
    }
    visit_model<Chain<6>, Chain<7>>(
        *model, "ictl.AdaptiveImpedance with rotation=", "a chain of 6 or 7 joints",
        [&](const auto& mdl) {
          using Model = std::decay_t<decltype(mdl)>;
          made = make_adaptive_with<Model, PdPotential<double, 3>, PoseTask>(mdl, a);
        });
    made->model = model;
    return made;
  }
  visit_model<TwoLinkArm<double>, Chain<3>, Chain<6>, Chain<7>>(
      *model, "ictl.AdaptiveImpedance", "two_link_arm or a chain (3, 6 or 7 joints)",
      [&](const auto& mdl) {
        using Model = std::decay_t<decltype(mdl)>;
        constexpr int M = Model::kTaskDim;
        if (a.potential == "pd") {
          made = make_adaptive_with<Model, PdPotential<double, M>>(mdl, a);
        } else if (a.potential == "tanh") {
          made = make_adaptive_with<Model, TanhPotential<double, M>>(mdl, a);
        } else {
          throw py::value_error("potential must be 'pd' or 'tanh', got '" + a.potential + "'");
        }
      });
  made->model = model;
  return made;
}

}  // namespace

void bind_controllers(py::module_& m) {
  py::class_<LawBase, std::shared_ptr<LawBase>>(
      m, "Law", "A law of the module (what ictl.simulate runs); built as one of its subclasses");
  py::class_<StiffnessBase, LawBase, std::shared_ptr<StiffnessBase>>(m, "SaturatingStiffness", R"(
[SS]'s saturating stiffness law (9), SP-SD (20)-(22) or SPD (23)-(24), on a model with B_g, B_J
(rotradi, scara, a chain), with s_Pj the linear-tanh saturation (34) (L_Pj = L_ratio M_Pj) and
s_Dj the hard saturation (35). Raises ValueError when a gain is invalid, T_i <= B_gi, or the
design fails (22)/(24) under `rule`.

rotation=dict(K_R=, K_W=, M_R=, M_W=[, axis=]) makes it the pose law on a chain of 6 or 7 joints
(ictl::SaturatingPoseStiffnessController): the tool frame held at q_d as well, by a saturating
rotational stiffness K_R [N m/rad] and damping K_W [N m s/rad] of bounds M_R, M_W [N m]
(sigma_R linear-tanh with L = L_ratio M_R, sigma_W hard), and the position part designed against
T_i - (M_R + M_W) on every revolute joint (ictl.tune(rotation_bound=) gives its bounds). With
axis= (a tool-frame vector) it holds only that axis' direction R_d s (the 5-row task: the tool's
roll about it is free).)")
      .def(py::init([](const ModelPtr& model, py::handle K_P, py::handle K_D, py::handle T,
                       py::handle M_P, py::handle M_D, const std::string& form,
                       const std::string& rule, double L_ratio, double null_damping,
                       double posture_stiffness, py::handle posture, double null_bound,
                       py::handle accuracy_tolerance, double loop_period, py::handle rotation) {
             return make_stiffness(model, K_P, K_D, T, M_P, M_D, form, rule, L_ratio, null_damping,
                                   posture_stiffness, posture, null_bound, accuracy_tolerance,
                                   loop_period, rotation);
           }),
           py::arg("model"), py::kw_only(), py::arg("K_P"), py::arg("K_D"), py::arg("T"),
           py::arg("M_P"), py::arg("M_D") = py::none(), py::arg("form") = "sp-sd",
           py::arg("rule") = "sufficient", py::arg("L_ratio") = 0.9, py::arg("null_damping") = 0.0,
           py::arg("posture_stiffness") = 0.0, py::arg("posture") = py::none(),
           py::arg("null_bound") = 0.0, py::arg("accuracy_tolerance") = 1e-3,
           py::arg("loop_period") = 0.0, py::arg("rotation") = py::none())
      .def(
          "step",
          [](const StiffnessBase& l, py::handle q, py::handle qd, py::handle x, py::handle fe,
             py::handle x_d, py::handle xd_d,
             py::handle q_d) { return l.step(q, qd, x, fe, x_d, xd_d, PoseArgs{q_d}); },
          py::arg("q"), py::arg("qd"), py::arg("x"), py::arg("fe"), py::arg("x_d"),
          py::arg("xd_d") = 0.0, py::arg("q_d") = py::none(),
          "One tick: the torque u of (7) for this measurement and reference (a pose law: and the "
          "target orientation q_d, a unit quaternion w, x, y, z)")
      .def(
          "evaluate",
          [](const StiffnessBase& l, py::handle q, py::handle qd, py::handle x, py::handle fe,
             py::handle x_d, py::handle xd_d,
             py::handle q_d) { return l.evaluate(q, qd, x, fe, x_d, xd_d, PoseArgs{q_d}); },
          py::arg("q"), py::arg("qd"), py::arg("x"), py::arg("fe"), py::arg("x_d"),
          py::arg("xd_d") = 0.0, py::arg("q_d") = py::none(),
          "The law's output: u, u_x, xbar, status (a pose law: and e_R, the orientation error, "
          "and m_R, the rotational moment)")
      .def_property_readonly("rotational_bound", &StiffnessBase::rotational_bound,
                             "M_R + M_W of a pose law, budgeted on every revolute joint (None "
                             "for the position law)")
      .def_property_readonly("design", &StiffnessBase::design,
                             "The design check of (19) with (22)/(24), both readings")
      .def("static_accuracy", &StiffnessBase::static_accuracy, py::arg("q"),
           "The dead band against Coulomb friction at configuration q")
      .def_property_readonly("sampled_loop", &StiffnessBase::sampled_loop,
                             "The sampled-loop check at loop_period (construction rejects an "
                             "unstable damping): per gain T lambda, the joint, the verdict and the "
                             "largest stable and smooth scales; empty findings without a period");

  py::class_<AdaptiveBase, LawBase, std::shared_ptr<AdaptiveBase>>(m, "AdaptiveImpedance", R"(
[AI]'s adaptive impedance law (16)-(19), (25) with the adaptation laws (17)-(18) and the
impedance filter (11), on a model with regressors (two_link_arm, a chain). The object holds the
controller state, initialised at the first step() from its measurement; reset() starts again.
Raises ValueError for an invalid or unset gain, (12) or (20) violated, or M0^ not positive
definite.

rotation=dict(M_d=, B_d=, K_d=, K_P=, K_D=) makes it the pose law on a chain of 6 or 7 joints
(ictl::AdaptivePoseImpedanceController, potential 'pd'): (16)-(19) on the six rows, with a
rotational impedance (11) of these isotropic gains driven by the contact moment me; (12) and
K_D > M_d are checked on the rotation too.)")
      .def(py::init([](const ModelPtr& model, py::handle K_P, py::handle M_d, py::handle B_d,
                       py::handle K_d, py::handle K_D, py::handle Gamma_d, py::handle Gamma_k,
                       py::handle Lambda_k, double lambda_, double lambda_a, py::handle theta_d0,
                       py::handle theta_k0, const std::string& potential,
                       const std::string& acceleration, py::handle torque_limit,
                       py::handle theta_d_min, py::handle theta_d_max, py::handle theta_k_min,
                       py::handle theta_k_max, py::handle posture, py::handle posture_stiffness,
                       py::handle posture_damping, double singularity, bool drop_indefinite_inertia,
                       double loop_period, py::handle rotation) {
             return make_adaptive(model, AdaptiveArgs{K_P,
                                                      M_d,
                                                      B_d,
                                                      K_d,
                                                      K_D,
                                                      Gamma_d,
                                                      Gamma_k,
                                                      Lambda_k,
                                                      lambda_,
                                                      lambda_a,
                                                      theta_d0,
                                                      theta_k0,
                                                      potential,
                                                      acceleration,
                                                      torque_limit,
                                                      theta_d_min,
                                                      theta_d_max,
                                                      theta_k_min,
                                                      theta_k_max,
                                                      posture,
                                                      posture_stiffness,
                                                      posture_damping,
                                                      singularity,
                                                      drop_indefinite_inertia,
                                                      loop_period,
                                                      rotation});
           }),
           py::arg("model"), py::kw_only(), py::arg("K_P"), py::arg("M_d"), py::arg("B_d"),
           py::arg("K_d"), py::arg("K_D"), py::arg("Gamma_d"), py::arg("Gamma_k"),
           py::arg("Lambda_k"), py::arg("lambda_"), py::arg("lambda_a"), py::arg("theta_d0"),
           py::arg("theta_k0"), py::arg("potential") = "pd", py::arg("acceleration") = "filtered",
           py::arg("torque_limit") = py::none(), py::arg("theta_d_min") = py::none(),
           py::arg("theta_d_max") = py::none(), py::arg("theta_k_min") = py::none(),
           py::arg("theta_k_max") = py::none(), py::arg("posture") = py::none(),
           py::arg("posture_stiffness") = py::none(), py::arg("posture_damping") = py::none(),
           py::arg("singularity") = 0.01, py::arg("drop_indefinite_inertia") = false,
           py::arg("loop_period") = 0.0, py::arg("rotation") = py::none())
      .def(
          "step",
          [](AdaptiveBase& l, py::handle q, py::handle qd, py::handle x, py::handle fe,
             py::handle x_d, py::handle xd_d, py::handle xdd_d, double dt, py::handle qdd,
             py::handle q_d, py::handle w_d, py::handle wd_d, py::handle me) {
            return l.step(q, qd, x, fe, x_d, xd_d, xdd_d, dt, qdd, PoseArgs{q_d, w_d, wd_d, me});
          },
          py::arg("q"), py::arg("qd"), py::arg("x"), py::arg("fe"), py::arg("x_d"),
          py::arg("xd_d") = 0.0, py::arg("xdd_d") = 0.0, py::arg("dt"), py::arg("qdd") = py::none(),
          py::arg("q_d") = py::none(), py::arg("w_d") = py::none(), py::arg("wd_d") = py::none(),
          py::arg("me") = py::none(),
          "One tick (ictl::step): the torque for this measurement; the state advances by dt (a "
          "pose law: and q_d (w, x, y, z), w_d, wd_d, the contact moment me)")
      .def(
          "evaluate",
          [](const AdaptiveBase& l, py::handle q, py::handle qd, py::handle x, py::handle fe,
             py::handle x_d, py::handle xd_d, py::handle xdd_d, py::handle qdd, py::handle q_d,
             py::handle w_d, py::handle wd_d, py::handle me) {
            return l.evaluate(q, qd, x, fe, x_d, xd_d, xdd_d, qdd, PoseArgs{q_d, w_d, wd_d, me});
          },
          py::arg("q"), py::arg("qd"), py::arg("x"), py::arg("fe"), py::arg("x_d"),
          py::arg("xd_d") = 0.0, py::arg("xdd_d") = 0.0, py::arg("qdd") = py::none(),
          py::arg("q_d") = py::none(), py::arg("w_d") = py::none(), py::arg("wd_d") = py::none(),
          py::arg("me") = py::none(),
          "The law's output at the current state, without advancing it (a pose law: and e_R, "
          "xi_R, zeta_R)")
      .def("reset", &AdaptiveBase::reset, "Back to the initial estimates at the next step()")
      .def_property_readonly("theta_d", &AdaptiveBase::theta_d, "theta_d^, the dynamic estimates")
      .def_property_readonly("theta_k", &AdaptiveBase::theta_k, "theta_k^, the kinematic estimates")
      .def_property_readonly("state", &AdaptiveBase::state,
                             "The packed controller state (None before the first step)")
      .def_property_readonly("sampled_loop", &AdaptiveBase::sampled_loop,
                             "The sampled-loop check at loop_period (construction rejects an "
                             "unstable damping): per gain T lambda, the joint, the verdict and the "
                             "largest stable and smooth scales; empty findings without a period");

  auto simulate = [](py::object law, const SpaceReference<double>& reference,
                     const SpaceEnvironment<double>& environment, py::handle q0, double duration,
                     py::handle qd0, double period, double step, std::optional<SensorLevels> sensor,
                     py::handle rate_limit, ModelPtr plant, const std::string& mujoco,
                     double mujoco_timestep, bool columns, py::handle orientation) {
    ArmRunArgs a{plant,      reference,       environment, q0,         qd0,
                 rate_limit, duration,        period,      step,       sensor,
                 mujoco,     mujoco_timestep, columns,     orientation};
    const auto& l = law.cast<const LawBase&>();  // a TypeError for anything else
    if (!a.plant) {
      a.plant = l.model;
    }
    return l.simulate(a);
  };
  m.def("_simulate", simulate, py::arg("law"), py::arg("reference"), py::arg("environment"),
        py::arg("q0"), py::arg("duration"), py::arg("qd0") = py::none(), py::arg("period") = 0.0,
        py::arg("step") = 1e-4, py::arg("sensor") = py::none(), py::arg("rate_limit") = py::none(),
        py::arg("plant") = py::none(), py::arg("mujoco") = "", py::arg("mujoco_timestep") = 1e-4,
        py::arg("columns") = true, py::arg("orientation") = py::none());

  m.def(
      "tune",
      [](const ModelPtr& model, py::handle T, const std::string& form, py::handle weights,
         py::handle split, double epsilon, double null_bound, std::optional<double> rotation_bound,
         double rotation_split) {
        py::dict r;
        visit_model<Rotradi<double>, Scara<double>, Chain<3>, Chain<6>, Chain<7>>(
            *model, "ictl.tune", "rotradi, scara or a chain (3, 6 or 7 joints)",
            [&](const auto& mdl) {
              using Model = std::decay_t<decltype(mdl)>;
              constexpr int N = Model::kDof, M = Model::kTaskDim;
              auto put = [&r](const StiffnessEnvelope<double, N, M>& e) {
                r["M_P"] = to_numpy(e.M_P);
                r["M_D"] = to_numpy(e.M_D);
                r["margin"] = to_numpy(e.margin);
                r["design"] = design_dict(e.design);
                r["report"] = e.report();
              };
              const Vector<double, N> t = vec<N>(T, "T", true);
              const Vector<double, M> w = vec<M>(weights, "weights", true);
              const Vector<double, M> rho = vec<M>(split, "split", true);
              if (rotation_bound) {
                if constexpr (detail::has_prismatic_joints<Model>::value) {
                  const auto e = pose_stiffness_envelope<double, N, M>(
                      t, mdl.gravity_bound(), mdl.jacobian_bound(), mdl.prismatic_joints(),
                      form_of(form), w, rho, *rotation_bound, rotation_split, epsilon, null_bound);
                  put(e.position);
                  r["M_R"] = e.M_R;
                  r["M_W"] = e.M_W;
                  r["largest_rotation_bound"] = e.largest_rotation_bound;
                  r["T_position"] = to_numpy(e.T_position);
                  r["report"] = e.report();
                } else {
                  throw py::value_error(
                      "ictl.tune: rotation_bound needs a chain; the papers' robots have no pose");
                }
              } else {
                put(stiffness_envelope<double, N, M>(t, mdl.gravity_bound(), mdl.jacobian_bound(),
                                                     form_of(form), w, rho, epsilon, null_bound));
              }
            });
        return r;
      },
      py::arg("model"), py::kw_only(), py::arg("T"), py::arg("form") = "sp-sd",
      py::arg("weights") = 1.0, py::arg("split") = default_envelope_split<double>(),
      py::arg("epsilon") = default_envelope_margin<double>(), py::arg("null_bound") = 0.0,
      py::arg("rotation_bound") = py::none(),
      py::arg("rotation_split") = default_envelope_split<double>(),
      "The torque envelope (ictl_tune): the largest M_P, M_D with |u_i| < T_i guaranteed, and "
      "the guaranteed margin per joint; with rotation_bound = M_R + M_W (a chain), the pose "
      "law's: M_R, M_W (M_W = rotation_split * rotation_bound) and the position part's bounds "
      "against T - rotation_bound on every revolute joint");
}

}  // namespace ictl::python
