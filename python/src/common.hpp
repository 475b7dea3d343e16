// What every part of the Python module shares: checked conversion of array arguments, the
// column table a run fills, and turning the library's errors into Python's.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ictl::python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// obj as a C-contiguous float64 array: a float64 C-contiguous numpy array is used as it is (no
/// copy); lists, scalars and integer or float32 arrays are converted. Anything that is not real
/// numbers is a TypeError naming the argument.
inline Array as_array(py::handle obj, const char* name) {
  py::array a = py::isinstance<py::array>(obj)
                    ? py::reinterpret_borrow<py::array>(obj)
                    : py::array(py::module_::import("numpy").attr("asarray")(obj));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + " must be real numbers (float64), got dtype " +
                         py::str(a.dtype()).cast<std::string>());
  }
  return Array::ensure(a);
}

/// obj as a vector of n values (a 1-d array of length n; a scalar too when `broadcast`); a wrong
/// size is a ValueError naming the argument and both sizes.
template <int N>
Eigen::Matrix<double, N, 1> vec(py::handle obj, const char* name, bool broadcast = false) {
  const Array a = as_array(obj, name);
  Eigen::Matrix<double, N, 1> v;
  if (broadcast && a.ndim() == 0) {
    v.setConstant(*a.data());
    return v;
  }
  if (a.ndim() != 1 || a.shape(0) != N) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) {
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    }
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(N) +
                          ",), got " + shape);
  }
  v = Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data());
  return v;
}

/// obj as an orientation: a unit quaternion (w, x, y, z), to 1e-6 (numpy's rounding passes, a
/// quaternion that was never normalised does not); anything else is a ValueError naming it.
inline Eigen::Quaterniond quaternion(py::handle obj, const char* name) {
  const Eigen::Vector4d v = vec<4>(obj, name);
  const double n = v.norm();
  if (!(std::abs(n - 1) <= 1e-6)) {
    throw py::value_error(std::string(name) +
                          " must be a unit quaternion (w, x, y, z), got one of "
                          "norm " +
                          std::to_string(n));
  }
  return Eigen::Quaterniond(v(0), v(1), v(2), v(3));
}

/// A fixed-size vector as a new numpy array.
template <class Derived>
py::array_t<double> to_numpy(const Eigen::MatrixBase<Derived>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto* p = a.mutable_data();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    p[i] = v(i);
  }
  return a;
}

/// A matrix as a new 2-d numpy array.
template <class Derived>
py::array_t<double> to_numpy_2d(const Eigen::MatrixBase<Derived>& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      r(i, j) = m(i, j);
    }
  }
  return a;
}

/// The columns of a run, filled row by row through the same interface as ictl::CsvRow (vectors
/// expand to prefix1..prefixN), so a run from Python has the CSV's columns and values.
class ColumnTable {
 public:
  ColumnTable& begin_row() {
    col_ = 0;
    return *this;
  }
  void end_row() {
    naming_ = false;
    ++rows_;
  }
  void add(const char* name, double value) {
    if (naming_) {
      names_.emplace_back(name);
      columns_.emplace_back();
    }
    columns_[col_++].push_back(value);
  }
  template <typename Derived>
  void add(const char* prefix, const Eigen::MatrixBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (naming_) {
        names_.push_back(std::string(prefix) + std::to_string(i + 1));
        columns_.emplace_back();
      }
      columns_[col_++].push_back(static_cast<double>(v(i)));
    }
  }

  /// The columns as a dict of 1-d numpy arrays in the order of the contract; each array owns the
  /// table's storage (moved, not copied).
  py::dict to_dict() {
    py::dict d;
    for (std::size_t i = 0; i < names_.size(); ++i) {
      auto* store = new std::vector<double>(std::move(columns_[i]));
      py::capsule owner(store, [](void* p) { delete static_cast<std::vector<double>*>(p); });
      d[py::str(names_[i])] =
          py::array_t<double>(static_cast<py::ssize_t>(store->size()), store->data(), owner);
    }
    columns_.clear();
    return d;
  }

 private:
  bool naming_ = true;
  std::size_t col_ = 0, rows_ = 0;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// A row sink that records nothing (a sweep needs the summary only).
struct NoColumns {
  template <class Loop, class Sig>
  void operator()(const Loop&, const Sig&) const {}
};

void bind_models(py::module_& m);
void bind_controllers(py::module_& m);
void bind_impedance_scenarios(py::module_& m);
void bind_stiffness_scenarios(py::module_& m);
void bind_panda(py::module_& m);
void bind_mujoco(py::module_& m);
void bind_arm(py::module_& m);
void bind_arena(py::module_& m);

}  // namespace ictl::python

namespace ictl::scenarios {
struct PandaModels;
}  // namespace ictl::scenarios

namespace ictl::python {

/// The Panda and the Panda with its tool from `urdf_dir`, loaded once per directory (panda.cpp;
/// built with urdfdom only): the Panda scenarios' and the arena's runs share them.
const scenarios::PandaModels& panda_models(const std::string& urdf_dir);

}  // namespace ictl::python
