#include "models.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

#ifdef ICTL_HAVE_URDF
#include "ictl/urdf/load.hpp"
#endif

namespace ictl::python {

namespace {

template <int N>
ModelPtr make_chain(const ChainDescription& d, const Eigen::Vector3d& axis) {
  auto m = std::make_shared<ModelOf<Chain<N>>>(
      Chain<N>(d, Eigen::Matrix3d::Identity(), {UncertainTranslation{"tool", axis}}),
      d.name.empty() ? "chain" : d.name);
  m->description = d;
  return m;
}

}  // namespace

ModelPtr chain_model(const ChainDescription& d, const Eigen::Vector3d& axis) {
  const ChainDescription n = normalize(d);  // counts the moving joints, checks every value
  switch (n.joints.size()) {
    case 3:
      return make_chain<3>(d, axis);
    case 6:
      return make_chain<6>(d, axis);
    case 7:
      return make_chain<7>(d, axis);
    default:
      throw py::value_error("ictl.chain: " + std::string(d.name.empty() ? "the chain" : d.name) +
                            " has " + std::to_string(n.joints.size()) +
                            " moving joints; the Python module is built for chains of 3, 6 or 7 "
                            "(C++ programs take any number)");
  }
}

void bind_models(py::module_& m) {
  py::class_<ModelBase, ModelPtr>(m, "Model", R"(A robot model: forward kinematics, Jacobian,
M(q), C(q, qd) qd, g(q), and where the model has them the bounds B_g, B_J of [SS]'s design
check and the parameter vectors theta_d, theta_k of [AI]. Built by two_link_arm(), rotradi(),
scara() or chain().)")
      .def_property_readonly("name", &ModelBase::name)
      .def_property_readonly("dof", &ModelBase::dof, "number of joints n")
      .def_property_readonly("task_dim", &ModelBase::task_dim, "number of task coordinates m")
      .def("position", &ModelBase::position, py::arg("q"), "x = K(q)")
      .def("jacobian", &ModelBase::jacobian, py::arg("q"), "J(q), m x n")
      .def("inertia", &ModelBase::inertia, py::arg("q"), "M(q), n x n")
      .def("coriolis", &ModelBase::coriolis, py::arg("q"), py::arg("qd"), "C(q, qd) qd")
      .def("gravity", &ModelBase::gravity, py::arg("q"), "g(q)")
      .def("gravity_bound", &ModelBase::gravity_bound, "B_g of Property 1 (None if absent)")
      .def("jacobian_bound", &ModelBase::jacobian_bound, "B_J of Property 2 (None if absent)")
      .def("dynamic_parameters", &ModelBase::dynamic_parameters, "theta_d (None if absent)")
      .def("kinematic_parameters", &ModelBase::kinematic_parameters, "theta_k (None if absent)")
      .def("orientation", &ModelBase::orientation, py::arg("q"),
           "The tool frame's orientation R(q) as a unit quaternion (w, x, y, z), base frame: a "
           "pose law's q_d (None for the papers' closed forms, which have no tool frame)")
      .def("angular_jacobian", &ModelBase::angular_jacobian, py::arg("q"),
           "J_w(q), 3 x n: the tool frame's angular velocity w = J_w qd (None without a frame)")
      .def("__repr__", [](const ModelBase& b) {
        return "<ictl.Model " + b.name() + ": " + std::to_string(b.dof()) + " joints, task of " +
               std::to_string(b.task_dim()) + ">";
      });

  m.def(
      "two_link_arm",
      []() -> ModelPtr {
        return std::make_shared<ModelOf<TwoLinkArm<double>>>(TwoLinkArm<double>(), "two_link_arm");
      },
      "[AI]'s 2-DOF direct-drive arm (Table 1, Section 5 friction)");
  m.def(
      "rotradi",
      []() -> ModelPtr {
        return std::make_shared<ModelOf<Rotradi<double>>>(Rotradi<double>(), "rotradi");
      },
      "[SS]'s reconstructed 3-DOF ROTRADI");
  m.def(
      "scara",
      []() -> ModelPtr {
        return std::make_shared<ModelOf<Scara<double>>>(Scara<double>(), "scara");
      },
      "[SS]'s SCARA (Coulomb friction included)");

  py::class_<ChainDescription>(m, "ChainDescription",
                               "A serial chain as data (joints, bodies, tool point, gravity), "
                               "as load_urdf() and load_mjcf() read it")
      .def_readonly("name", &ChainDescription::name)
      .def_property_readonly("joints",
                             [](const ChainDescription& d) {
                               std::vector<std::string> names;
                               for (const auto& j : d.joints) {
                                 names.push_back(j.name);
                               }
                               return names;
                             })
      .def_property_readonly("tool", [](const ChainDescription& d) { return to_numpy(d.tool); })
      .def_property_readonly(
          "armature",
          [](const ChainDescription& d) {
            py::dict a;
            for (const auto& j : d.joints) {
              if (j.kind != JointKind::fixed) {
                a[py::str(j.name)] = j.armature;
              }
            }
            return a;
          },
          "The rotor inertia reflected to each moving joint [kg m^2 or kg]")
      .def(
          "with_armature",
          [](const ChainDescription& d, const std::map<std::string, double>& armature) {
            return with_armature(
                d, std::vector<std::pair<std::string, double>>(armature.begin(), armature.end()));
          },
          py::arg("armature"),
          "A copy with the rotor inertias of the joints named ({joint: kg m^2}), added to M_ii: "
          "URDF has no field for them. Raises ValueError for an unknown joint or a negative value")
      .def("__repr__", [](const ChainDescription& d) {
        std::size_t moving = 0;
        for (const auto& j : d.joints) {
          moving += j.kind != JointKind::fixed;
        }
        return "<ictl.ChainDescription " + d.name + ": " + std::to_string(d.joints.size()) +
               " joints, " + std::to_string(moving) + " moving>";
      });

  m.def(
      "chain",
      [](const ChainDescription& d, py::handle tool_axis) {
        const Eigen::Vector3d axis = vec<3>(tool_axis, "tool_axis");
        if (!(std::abs(axis.norm() - 1.0) < 1e-9)) {
          throw py::value_error("ictl.chain: tool_axis must be a unit vector");
        }
        return chain_model(d, axis);
      },
      py::arg("description"), py::arg("tool_axis") = std::vector<double>{0, 0, 1},
      R"(The chain model of a description (3, 6 or 7 moving joints): task = the tool point's
position; theta_k = the tool point's offset along tool_axis (in the last link's frame), the
kinematic parameter the adaptive law estimates. Raises ValueError naming the joint or body of an
invalid description.)");

#ifdef ICTL_HAVE_URDF
  m.def(
      "load_urdf",
      [](const std::string& path, const std::string& base, const std::string& tip, py::handle tool,
         const std::string& below_tip) {
        if (below_tip != "merge" && below_tip != "ignore") {
          throw py::value_error("below_tip must be 'merge' or 'ignore', got '" + below_tip + "'");
        }
        return urdf::load_chain(
            path, base, tip, vec<3>(tool, "tool"),
            below_tip == "merge" ? urdf::BelowTip::merge : urdf::BelowTip::ignore);
      },
      py::arg("path"), py::arg("base"), py::arg("tip"),
      py::arg("tool") = std::vector<double>{0, 0, 0}, py::arg("below_tip") = "merge",
      "The chain of a URDF file from link `base` to link `tip`, tool point `tool` in the tip's "
      "frame (gravity -9.81 along the base's z); below_tip='merge' welds what hangs below the tip "
      "into it, 'ignore' leaves it out (the arm without what it holds)");
  m.attr("have_urdf") = true;
#else
  m.attr("have_urdf") = false;
#endif
}

}  // namespace ictl::python
