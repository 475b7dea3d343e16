// One Python type for every model: the closed forms of the papers' robots and chains of 3, 6 or 7
// joints (from code, URDF or MJCF), each held behind ModelBase so the controllers' constructors
// can recover the concrete C++ type and build the same law a C++ program builds.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "common.hpp"
#include "ictl/models/chain/chain.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#include "ictl/models/two_link_arm.hpp"

namespace ictl::python {

/// A chain as Python builds it: the task is the tool point's position, and its one kinematic
/// parameter (the adaptive law's theta_k) is the tool point's offset along an axis of the last
/// link's frame; the Panda scenarios use this type (scenarios::PandaChain).
template <int N>
using Chain = ChainModel<double, N, 3, 1>;

struct ModelBase {
  virtual ~ModelBase() = default;
  /// A chain's description (the MuJoCo plant of its file needs the armature and joint names).
  std::optional<ChainDescription> description;
  virtual std::string name() const = 0;
  virtual int dof() const = 0;
  virtual int task_dim() const = 0;
  virtual py::array_t<double> position(py::handle q) const = 0;
  virtual py::array_t<double> jacobian(py::handle q) const = 0;
  virtual py::array_t<double> inertia(py::handle q) const = 0;
  virtual py::array_t<double> coriolis(py::handle q, py::handle qd) const = 0;
  virtual py::array_t<double> gravity(py::handle q) const = 0;
  virtual py::object gravity_bound() const = 0;   ///< None where the model has no B_g
  virtual py::object jacobian_bound() const = 0;  ///< None where the model has no B_J
  virtual py::object dynamic_parameters() const = 0;
  virtual py::object kinematic_parameters() const = 0;
  virtual py::object orientation(py::handle q) const = 0;       ///< None without a tool frame
  virtual py::object angular_jacobian(py::handle q) const = 0;  ///< None without a tool frame
};

template <class T, class = void>
struct has_bounds : std::false_type {};
template <class T>
struct has_bounds<T, std::void_t<decltype(std::declval<const T&>().gravity_bound())>>
    : std::true_type {};
template <class T, class = void>
struct has_parameters : std::false_type {};
template <class T>
struct has_parameters<T, std::void_t<decltype(std::declval<const T&>().dynamic_parameters())>>
    : std::true_type {};

template <class T, class = void>
struct has_orientation : std::false_type {};
template <class T>
struct has_orientation<
    T, std::void_t<decltype(std::declval<const T&>().orientation(std::declval<const T&>().workspace(
           std::declval<typename T::JointVector>())))>> : std::true_type {};

template <class M>
struct ModelOf final : ModelBase {
  M model;
  std::string label;
  ModelOf(M m, std::string l) : model(std::move(m)), label(std::move(l)) {}
  static constexpr int N = M::kDof;

  std::string name() const override { return label; }
  int dof() const override { return M::kDof; }
  int task_dim() const override { return M::kTaskDim; }
  typename M::Workspace ws(py::handle q) const { return model.workspace(vec<N>(q, "q")); }
  py::array_t<double> position(py::handle q) const override {
    return to_numpy(model.position(ws(q)));
  }
  py::array_t<double> jacobian(py::handle q) const override {
    return to_numpy_2d(model.jacobian(ws(q)));
  }
  py::array_t<double> inertia(py::handle q) const override {
    return to_numpy_2d(model.inertia(ws(q)));
  }
  py::array_t<double> coriolis(py::handle q, py::handle qd) const override {
    return to_numpy(model.coriolis(ws(q), vec<N>(qd, "qd")));
  }
  py::array_t<double> gravity(py::handle q) const override {
    return to_numpy(model.gravity(ws(q)));
  }
  py::object gravity_bound() const override {
    if constexpr (has_bounds<M>::value) {
      return to_numpy(model.gravity_bound());
    } else {
      return py::none();
    }
  }
  py::object jacobian_bound() const override {
    if constexpr (has_bounds<M>::value) {
      return to_numpy(model.jacobian_bound());
    } else {
      return py::none();
    }
  }
  py::object dynamic_parameters() const override {
    if constexpr (has_parameters<M>::value) {
      return to_numpy(model.dynamic_parameters());
    } else {
      return py::none();
    }
  }
  py::object kinematic_parameters() const override {
    if constexpr (has_parameters<M>::value) {
      return to_numpy(model.kinematic_parameters());
    } else {
      return py::none();
    }
  }
  py::object orientation(py::handle q) const override {
    if constexpr (has_orientation<M>::value) {
      const Eigen::Quaterniond r(model.orientation(ws(q)));
      return to_numpy(Eigen::Vector4d(r.w(), r.x(), r.y(), r.z()));
    } else {
      return py::none();
    }
  }
  py::object angular_jacobian(py::handle q) const override {
    if constexpr (has_orientation<M>::value) {
      return to_numpy_2d(model.angular_jacobian(ws(q)));
    } else {
      return py::none();
    }
  }
};

using ModelPtr = std::shared_ptr<ModelBase>;

/// Calls f(model) with the concrete model behind `base` among the types Ts...; a model of another
/// type is a TypeError naming what `who` accepts.
template <class... Ts, class F>
void visit_model(const ModelBase& base, const char* who, const char* accepted, F&& f) {
  bool done = false;
  auto try_one = [&](auto tag) {
    using T = typename decltype(tag)::type;
    if (!done) {
      if (const auto* p = dynamic_cast<const ModelOf<T>*>(&base)) {
        done = true;
        f(p->model);
      }
    }
  };
  (try_one(std::common_type<Ts>{}), ...);
  if (!done) {
    throw py::type_error(std::string(who) + ": the model " + base.name() + " is not one of " +
                         accepted);
  }
}

}  // namespace ictl::python
