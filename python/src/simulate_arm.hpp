// ictl.simulate's run of a law on a chain (ictl::run_arm, or ictl::mujoco::run_arm): the template
// both instantiation units use, arm.cpp for the position laws and arm_pose.cpp for the pose laws
// (two units: the module's build compiles them side by side).
#pragma once

#include <mutex>
#include <string>

#include "arm.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/sim/arm_run.hpp"
#ifdef ICTL_HAVE_MUJOCO
#include "ictl/mujoco/arm_run.hpp"
#endif

namespace ictl::python {

namespace detail_arm {

template <int N>
inline py::dict summary_dict(const ArmSummary<N>& s) {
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
  if (!std::isnan(s.angle_max)) {  // a pose law: |e(R_d, R)| to the target orientation [rad]
    d["angle_max"] = s.angle_max;
    d["angle_end"] = s.angle_end;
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
inline mujoco::Model mujoco_model(const ArmRunArgs& a, const ChainDescription& d) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string& f = a.mujoco;
  if (f.size() > 5 && f.compare(f.size() - 5, 5, ".urdf") == 0) {
    return mujoco::Model::from_urdf(f, d, a.mujoco_timestep);
  }
  return mujoco::Model::from_file(f);
}
#endif

}  // namespace detail_arm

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
  // The run against a reference: the position's, or for a pose law the position's with the
  // orientation held (HeldOrientation).
  auto run = [&](const auto& reference) {
    if (a.mujoco.empty()) {
      const auto sum = [&] {
        py::gil_scoped_release nogil;
        return run_arm(plant->model, law, a.environment, reference, s, sink);
      }();
      return py::make_tuple(table.to_dict(), detail_arm::summary_dict(sum));
    }
#ifdef ICTL_HAVE_MUJOCO
    if (!a.plant->description) {
      throw py::value_error("ictl.simulate: a MuJoCo plant needs the chain's description");
    }
    const ChainDescription& d = *a.plant->description;
    const auto sum = [&] {
      py::gil_scoped_release nogil;
      const mujoco::Model mj = detail_arm::mujoco_model(a, d);
      const mujoco::Plant<N, M> mp(mj, mj.tool_body(d), normalize(d).tool,
                                   Eigen::Matrix3d::Identity());
      return mujoco::run_arm(mp, plant->model, law, a.environment, reference, s, sink);
    }();
    return py::make_tuple(table.to_dict(), detail_arm::summary_dict(sum));
#else
    throw py::value_error("ictl.simulate: this build of ictl has no MuJoCo");
#endif
  };
  if constexpr (is_pose_law<Law>) {
    const Eigen::Quaterniond q_d =
        a.orientation.is_none()
            ? Eigen::Quaterniond(law.model().orientation(law.model().workspace(s.q0)))
            : quaternion(a.orientation, "orientation");
    return run(HeldOrientation<double, SpaceReference<double>>(a.reference, q_d));
  } else {
    if (!a.orientation.is_none()) {
      throw py::value_error(
          "ictl.simulate: orientation is the target of a pose law (built with rotation=); this "
          "law controls the tool point only");
    }
    return run(a.reference);
  }
}

}  // namespace ictl::python
