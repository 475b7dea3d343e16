// ictl.simulate: either law on a chain with a user's reference, environment, sensor and period,
// on the library's plant or on MuJoCo, with the scenarios' columns and an arm summary; and the
// run-time reference and environment it takes (ictl.Reference, ictl.Environment).
#include "arm.hpp"

#include <mutex>

#include "ictl/sim/arm_run.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/arm_run.hpp"
#endif

namespace ictl::python {

namespace {

template <int N>
py::dict summary_dict(const ArmSummary<N>& s) {
  py::dict d;
  d["rows"] = s.rows;
  d["u_peak"] = to_numpy(s.peak);
  d["margin"] = s.margin;
  d["margin_joint"] = s.margin_joint;
  d["clipped"] = s.clipped;
  d["torque_rate"] = s.rate.worst;
  d["torque_rate_joint"] = s.rate.joint;
  d["chatter_fraction"] = s.rate.chatter_fraction();
  d["chatter_joint"] = s.rate.chatter_joint();
  d["error_rms"] = s.error_rms;
  d["error_max"] = s.error_max;
  d["error_tail"] = s.error_tail;
  d["error_end"] = s.error_end;
  d["error_growth"] = s.growth.factor();
  d["fe_max"] = s.fe_max;
  d["fe_tail"] = s.fe_tail;
  d["fe_end"] = s.fe_end;
  d["qd_end"] = s.qd_end;
  d["faults"] = s.faults;
  d["damped"] = s.damped;
  d["indefinite"] = s.indefinite;
  if (!std::isnan(s.fe_star)) {
    d["fe_star"] = s.fe_star;
    d["residual"] = s.residual;
  }
  if (!std::isnan(s.tilt_max)) {  // the tool's tilt from its start direction [rad]
    d["tilt_max"] = s.tilt_max;
    d["tilt_tail"] = s.tilt_tail;
    d["tilt_end"] = s.tilt_end;
  }
  if (s.theta_k_end.size() > 0) {
    d["theta_k_end"] = to_numpy(s.theta_k_end);
    d["theta_d_end"] = to_numpy(s.theta_d_end);
  }
  d["report"] = s.report();
  d["diverged"] = s.end.diverged;
  d["diverged_at"] = s.end.t;
  d["divergence"] = s.end.what;
  return d;
}

#ifdef ICTL_HAVE_MUJOCO
// MuJoCo's model of the plant's file: a URDF with the chain's rotors, timestep and RK4, or an MJCF
// as it is. Loading is serialised: runs in threads load at once.
mujoco::Model mujoco_model(const ArmRunArgs& a, const ChainDescription& d) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string& f = a.mujoco;
  if (f.size() > 5 && f.compare(f.size() - 5, 5, ".urdf") == 0) {
    return mujoco::Model::from_urdf(f, d, a.mujoco_timestep);
  }
  return mujoco::Model::from_file(f);
}
#endif

}  // namespace

template <class Law>
py::tuple simulate_arm(const Law& law, const ArmRunArgs& a) {
  constexpr int N = Law::N, M = Law::M;
  using Model = std::decay_t<decltype(law.model())>;
  const auto* plant = dynamic_cast<const ModelOf<Model>*>(a.plant.get());
  if (plant == nullptr) {
    throw py::type_error("ictl.simulate: the plant " + a.plant->name() + " is not a chain of " +
                         std::to_string(N) + " joints like the law's model");
  }
  ArmRunSettings<N, M> s;
  s.q0 = vec<N>(a.q0, "q0");
  if (!a.qd0.is_none()) {
    s.qd0 = vec<N>(a.qd0, "qd0", true);
  }
  if (!a.rate_limit.is_none()) {
    s.rate_limit = vec<N>(a.rate_limit, "rate_limit", true);
  }
  s.duration = a.duration;
  s.period = a.period;
  s.step = a.step;
  if (a.sensor) {
    s.sensor = sensor_settings<N, M>(*a.sensor);
  }
  const bool sensor_on = a.sensor && a.sensor->any();
  ColumnTable table;
  auto sink = [&](const auto& controller, const auto& sig) {
    if (a.columns) {
      record_arm_row(table.begin_row(), controller, sig, a.environment, plant->model, sensor_on);
      table.end_row();
    }
  };
  if (a.mujoco.empty()) {
    const auto sum = [&] {
      py::gil_scoped_release nogil;
      return run_arm(plant->model, law, a.environment, a.reference, s, sink);
    }();
    return py::make_tuple(table.to_dict(), summary_dict(sum));
  }
#ifdef ICTL_HAVE_MUJOCO
  if (!a.plant->description) {
    throw py::value_error("ictl.simulate: a MuJoCo plant needs the chain's description");
  }
  const ChainDescription& d = *a.plant->description;
  const auto sum = [&] {
    py::gil_scoped_release nogil;
    const mujoco::Model mj = mujoco_model(a, d);
    const mujoco::Plant<N, M> mp(mj, mj.tool_body(d), normalize(d).tool,
                                 Eigen::Matrix3d::Identity());
    return mujoco::run_arm(mp, plant->model, law, a.environment, a.reference, s, sink);
  }();
  return py::make_tuple(table.to_dict(), summary_dict(sum));
#else
  throw py::value_error("ictl.simulate: this build of ictl has no MuJoCo");
#endif
}

// The laws ictl.SaturatingStiffness and ictl.AdaptiveImpedance build on a chain.
#define ICTL_CHAIN_LAWS(N)                                                           \
  template py::tuple simulate_arm(const ChainStiffness<N>&, const ArmRunArgs&);      \
  template py::tuple simulate_arm(const ChainAdaptive<N, PdPotential<double, 3>>&,   \
                                  const ArmRunArgs&);                                \
  template py::tuple simulate_arm(const ChainAdaptive<N, TanhPotential<double, 3>>&, \
                                  const ArmRunArgs&);
ICTL_CHAIN_LAWS(3)
ICTL_CHAIN_LAWS(6)
ICTL_CHAIN_LAWS(7)
#undef ICTL_CHAIN_LAWS

void bind_arm(py::module_& m) {
  using Ref = SpaceReference<double>;
  using V3 = Eigen::Vector3d;
  auto ref_dict = [](const TaskReference<double, 3>& r) {
    py::dict d;
    d["x"] = to_numpy(r.x);
    d["xd"] = to_numpy(r.xd);
    d["xdd"] = to_numpy(r.xdd);
    return d;
  };
  py::class_<Ref>(m, "Reference", R"(A reference for the tool point, one of: hold(x),
waypoints(start, points, durations), line(start, end, duration), move(start, end, duration,
start_time) (minimum jerk), circle(centre, normal, start, omega, ramp). at(t) gives x_d and its
first two derivatives.)")
      .def_static(
          "hold", [](py::handle x) { return Ref::hold(vec<3>(x, "x")); }, py::arg("x"),
          "x held from t = 0")
      .def_static(
          "waypoints",
          [](py::handle start, const std::vector<py::handle>& points,
             const std::vector<double>& durations) {
            std::vector<V3> p;
            for (const auto& h : points) {
              p.push_back(vec<3>(h, "points"));
            }
            return Ref::waypoints(vec<3>(start, "start"), p, durations);
          },
          py::arg("start"), py::arg("points"), py::arg("durations"),
          "From start through each point at constant speed (durations[k] for segment k), the "
          "last point held")
      .def_static(
          "line",
          [](py::handle from, py::handle to, double duration) {
            return Ref::line(vec<3>(from, "start"), vec<3>(to, "end"), duration);
          },
          py::arg("start"), py::arg("end"), py::arg("duration"),
          "The straight line at constant speed, then the end held (the velocity steps)")
      .def_static(
          "move",
          [](py::handle from, py::handle to, double duration, double start_time) {
            return Ref::move(vec<3>(from, "start"), vec<3>(to, "end"), duration, start_time);
          },
          py::arg("start"), py::arg("end"), py::arg("duration"), py::arg("start_time") = 0.0,
          "The straight line with the minimum-jerk profile (C^2), start held before start_time")
      .def_static(
          "circle",
          [](py::handle centre, py::handle normal, py::handle start, double omega, double ramp) {
            return Ref::circle(vec<3>(centre, "centre"), vec<3>(normal, "normal"),
                               vec<3>(start, "start"), omega, ramp);
          },
          py::arg("centre"), py::arg("normal"), py::arg("start"), py::arg("omega"),
          py::arg("ramp") = 0.0,
          "The circle through start about centre in the plane of `normal`, at omega rad/s "
          "reached along a minimum-jerk ramp of `ramp` s (0: full speed at once)")
      .def(
          "at", [ref_dict](const Ref& r, double t) { return ref_dict(r.at(t)); }, py::arg("t"),
          "{'x', 'xd', 'xdd'} at time t")
      .def_property_readonly("kind", &Ref::kind)
      .def_property_readonly("rest_time", &Ref::rest_time,
                             "When x_d comes to rest for good (infinity for a circle)")
      .def("__copy__", [](const Ref& r) { return r; })
      .def("__deepcopy__", [](const Ref& r, py::dict) { return r; })
      .def("__repr__",
           [](const Ref& r) { return std::string("<ictl.Reference ") + r.kind() + ">"; });

  using Env = SpaceEnvironment<double>;
  py::class_<Env>(m, "Environment", "Free space (free()) or a plane (plane(point, normal, k_e))")
      .def_static("free", [] { return Env(); })
      .def_static(
          "plane",
          [](py::handle point, py::handle normal, double k_e) {
            return Env(
                PlaneSurface<double, 3>(vec<3>(point, "point"), vec<3>(normal, "normal"), k_e));
          },
          py::arg("point"), py::arg("normal"), py::arg("k_e"),
          "The unilateral spring surface (8): a point on it, its normal towards the free side, "
          "its stiffness [N/m]")
      .def(
          "force",
          [](const Env& e, py::handle x) { return to_numpy(e.force(vec<3>(x, "x"), V3::Zero())); },
          py::arg("x"), "The force f_e the tool point at x exerts")
      .def_property_readonly("is_free", &Env::free)
      .def("__copy__", [](const Env& e) { return e; })
      .def("__deepcopy__", [](const Env& e, py::dict) { return e; })
      .def("__repr__", [](const Env& e) {
        return std::string("<ictl.Environment ") + (e.free() ? "free" : "plane") + ">";
      });
}

}  // namespace ictl::python
