// ictl.simulate: either position law on a chain with a user's reference, environment, sensor and
// period, on the library's plant or on MuJoCo, with the scenarios' columns and an arm summary (the
// pose laws' runs are in arm_pose.cpp); and the run-time reference and environment it takes
// (ictl.Reference, ictl.Environment).
#include "simulate_arm.hpp"

namespace ictl::python {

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
