// The comparison's figures of merit (docs/comparison.md, "Metrics"), accumulated tick by tick
// from what any controller behind the robot interface reports: one definition for every
// controller, scene and plant, tested on known traces (tests/test_baselines.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "ictl/core/types.hpp"

namespace ictl::scenarios {

/// One tick's signals, as the arena's loop reports them.
struct ArenaTick {
  using Vec7 = Vector<double, 7>;
  double t = 0;                  ///< the tick's time [s]
  double dt = 1e-3;              ///< the time until the next tick [s]
  Vec7 u_demand = Vec7::Zero();  ///< the controller's total torque before any clip or clamp
  Vec7 u_sent = Vec7::Zero();    ///< the command sent to the robot (without gravity)
  Vec7 qd = Vec7::Zero();        ///< the true joint velocities
  bool limited = false;          ///< a clip, clamp or rate limit changed the command
  std::uint8_t events = 0;       ///< what would stop a Franka (RobotEvent bits)
  double position_error = 0;     ///< |x - x_d| [m]
  double angle_error = 0;        ///< |e(R_d, R)| [rad]
  double tilt = 0;               ///< the angle between the tool axis and its desired one [rad]
  double force = 0;              ///< the normal contact force [N]
  double normal_speed = 0;       ///< the tool point's speed into the surface [m/s]
};

/// One row of arena.csv's figures (CONVENTIONS.md, "The comparison of controllers").
struct ArenaFigures {
  double max_u_over_T = 0;
  long samples_at_limit = 0;
  double max_rate = 0;
  double clip_fraction = 0;
  long stop_events = 0;
  double pose_rms = std::numeric_limits<double>::quiet_NaN();
  double pose_max = std::numeric_limits<double>::quiet_NaN();
  double tilt_max = 0, angle_max = 0;
  double force_peak = 0;
  double contact_speed = std::numeric_limits<double>::quiet_NaN();  ///< at the first contact [m/s]
  double force_final = std::numeric_limits<double>::quiet_NaN();
  double force_overshoot = std::numeric_limits<double>::quiet_NaN();
  double settling_time = std::numeric_limits<double>::quiet_NaN();
  double force_error = std::numeric_limits<double>::quiet_NaN();
  double position_final = std::numeric_limits<double>::quiet_NaN();
  double effort = 0, energy = 0;
  bool diverged = false;
  long ticks = 0;
};

/// What a scene asks of the figures: the force it designs for (contact scenes), the step whose
/// settling it times (the step scene), where the final values are read.
struct ArenaTargets {
  double force = std::numeric_limits<double>::quiet_NaN();      ///< f_d [N]; NaN: no contact
  double step_time = std::numeric_limits<double>::quiet_NaN();  ///< when x_d steps [s]
  double step_size = 0;         ///< |x_d jump| [m]; settling within 5 % of it
  double final_window = 0.5;    ///< the final values are means over this last span [s]
  double contact_force = 0.1;   ///< above it a tick is in contact [N]
  double rate_robot_dt = 1e-3;  ///< the robot's tick the rate is measured over [s]
};

/// Accumulates ArenaTicks; figures() reads the run off them.
///
/// - max_u_over_T, samples_at_limit: u_demand against T (a sample with some |u_i| >= T_i).
/// - max_rate: max |u_sent(k) - u_sent(k-1)| / 1 ms (the robot's tick), from 0 before the first.
/// - clip_fraction: the share of ticks with `limited`; stop_events: ticks with any event.
/// - pose_rms, pose_max: |x - x_d| over the free-motion ticks (force at most contact_force).
/// - tilt_max, angle_max: over every tick.
/// - contact_speed: the tool's speed into the surface at the first tick in contact.
/// - force: f_final the mean over the final window; overshoot (f_peak - f_final) / f_final in %;
///   settling: from the first contact to the last tick with |f - f_final| > 5 % f_final; the
///   error f_final - f_d. With no contact at the end (f_final below contact_force) the overshoot
///   and settling are NaN and the error is -f_d.
/// - the step scene: settling from step_time to the last tick with |x - x_d| > 5 % step_size.
/// - effort: the integral of u_sent^T u_sent; energy: of |u_sent^T qd| (what the controller adds
///   to the robot's gravity holding).
class ArenaMetrics {
 public:
  ArenaMetrics(const Vector<double, 7>& T, const ArenaTargets& targets) : T_(T), x_(targets) {}

  void add(const ArenaTick& k) {
    f_.ticks++;
    const double r = k.u_demand.cwiseAbs().cwiseQuotient(T_).maxCoeff();
    f_.max_u_over_T = std::max(f_.max_u_over_T, std::isfinite(r) ? r : kInf);
    f_.samples_at_limit += !(r < 1);
    f_.max_rate =
        std::max(f_.max_rate, (k.u_sent - last_sent_).cwiseAbs().maxCoeff() / x_.rate_robot_dt);
    last_sent_ = k.u_sent;
    limited_ += k.limited;
    f_.stop_events += k.events != 0;
    if (k.force <= x_.contact_force) {
      free_sq_ += k.position_error * k.position_error;
      free_n_++;
      pose_max_ = std::max(pose_max_, k.position_error);
    } else if (!(first_contact_ >= 0)) {
      first_contact_ = k.t;
      f_.contact_speed = k.normal_speed;
    }
    f_.tilt_max = std::max(f_.tilt_max, k.tilt);
    f_.angle_max = std::max(f_.angle_max, k.angle_error);
    f_.force_peak = std::max(f_.force_peak, k.force);
    f_.effort += k.u_sent.squaredNorm() * k.dt;
    f_.energy += std::abs(k.u_sent.dot(k.qd)) * k.dt;
    trace_.push_back({k.t, k.force, k.position_error});
    end_ = k.t;
  }

  /// The run stopped early (the state left its bound).
  void diverged() { f_.diverged = true; }

  ArenaFigures figures() const {
    ArenaFigures f = f_;
    f.clip_fraction =
        f.ticks > 0 ? static_cast<double>(limited_) / static_cast<double>(f.ticks) : 0;
    if (free_n_ > 0) {
      f.pose_rms = std::sqrt(free_sq_ / static_cast<double>(free_n_));
      f.pose_max = pose_max_;
    }
    double sum_f = 0, sum_x = 0;
    long n = 0;
    for (const Point& p : trace_) {
      if (p.t >= end_ - x_.final_window) {
        sum_f += p.force;
        sum_x += p.position_error;
        n++;
      }
    }
    if (n > 0) {
      f.force_final = sum_f / static_cast<double>(n);
      f.position_final = sum_x / static_cast<double>(n);
    }
    if (std::isfinite(x_.force)) {
      f.force_error = (f.force_final > x_.contact_force ? f.force_final : 0.0) - x_.force;
      if (f.force_final > x_.contact_force && first_contact_ >= 0) {
        f.force_overshoot = 100 * (f.force_peak - f.force_final) / f.force_final;
        double last_out = first_contact_;
        for (const Point& p : trace_) {
          if (p.t >= first_contact_ && std::abs(p.force - f.force_final) > 0.05 * f.force_final) {
            last_out = p.t;
          }
        }
        f.settling_time = last_out - first_contact_;
      }
    }
    if (std::isfinite(x_.step_time) && x_.step_size > 0) {
      double last_out = x_.step_time;
      for (const Point& p : trace_) {
        if (p.t >= x_.step_time && p.position_error > 0.05 * x_.step_size) {
          last_out = p.t;
        }
      }
      f.settling_time = last_out - x_.step_time;
    }
    return f;
  }

 private:
  struct Point {
    double t, force, position_error;
  };
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Vector<double, 7> T_;
  ArenaTargets x_;
  ArenaFigures f_;
  Vector<double, 7> last_sent_ = Vector<double, 7>::Zero();
  long limited_ = 0;
  double free_sq_ = 0, pose_max_ = 0;
  long free_n_ = 0;
  double first_contact_ = -1, end_ = 0;
  std::vector<Point> trace_;
};

}  // namespace ictl::scenarios
