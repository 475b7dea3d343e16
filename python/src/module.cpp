// The extension module ictl._ictl; the package ictl (python/ictl) wraps it.
#include "common.hpp"
#include "ictl/scenarios/runner.hpp"
#include "ictl/version.hpp"

PYBIND11_MODULE(_ictl, m) {
  namespace py = pybind11;
  using ictl::SensorLevels;
  m.doc() = "ictl: interaction controllers for robot manipulators (C++ extension)";
  m.attr("__version__") = ICTL_VERSION_STRING;

  py::class_<SensorLevels>(m, "Sensor", R"(The sensor model of a fixed-period run
(ictl::SensorModel, the same level on every joint or axis): Gaussian noise (standard deviations)
on q, qd, x, f_e; encoder resolution of q; force-sensor bias; a delay in periods; the seed.)")
      .def(py::init([](double q_noise, double qd_noise, double x_noise, double fe_noise,
                       double encoder, double fe_bias, int delay, std::uint64_t seed) {
             SensorLevels l;
             l.q_noise = q_noise;
             l.qd_noise = qd_noise;
             l.x_noise = x_noise;
             l.fe_noise = fe_noise;
             l.encoder = encoder;
             l.fe_bias = fe_bias;
             l.delay = delay;
             l.seed = seed;
             ictl::sensor_model<1, 1>(l);  // rejects negative or non-finite levels
             return l;
           }),
           py::kw_only(), py::arg("q_noise") = 0.0, py::arg("qd_noise") = 0.0,
           py::arg("x_noise") = 0.0, py::arg("fe_noise") = 0.0, py::arg("encoder") = 0.0,
           py::arg("fe_bias") = 0.0, py::arg("delay") = 0, py::arg("seed") = 1)
      .def_readwrite("q_noise", &SensorLevels::q_noise)
      .def_readwrite("qd_noise", &SensorLevels::qd_noise)
      .def_readwrite("x_noise", &SensorLevels::x_noise)
      .def_readwrite("fe_noise", &SensorLevels::fe_noise)
      .def_readwrite("encoder", &SensorLevels::encoder)
      .def_readwrite("fe_bias", &SensorLevels::fe_bias)
      .def_readwrite("delay", &SensorLevels::delay)
      .def_readwrite("seed", &SensorLevels::seed)
      .def_property_readonly("active", &SensorLevels::any);

  ictl::python::bind_models(m);
  ictl::python::bind_arm(m);
  ictl::python::bind_controllers(m);
  ictl::python::bind_impedance_scenarios(m);
  ictl::python::bind_stiffness_scenarios(m);
  ictl::python::bind_panda(m);
  ictl::python::bind_arena(m);
#ifdef ICTL_HAVE_MUJOCO
  ictl::python::bind_mujoco(m);
  m.attr("have_mujoco") = true;
#else
  m.attr("have_mujoco") = false;
#endif
}
