// Task-space references of [SS] Section 5.2: a constant set point (Test 1) and straight segments
// between waypoints, each covered at constant speed in a given time (Tests 2-3).
#pragma once

#include <vector>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

template <typename Scalar, int M>
class SetPoint {
 public:
  explicit SetPoint(const Vector<Scalar, M>& x) : x_(x) {
    detail::require_all_finite("ictl::SetPoint", "x_d", x);
  }
  TaskReference<Scalar, M> at(Scalar /*t*/) const {
    TaskReference<Scalar, M> r;
    r.x = x_;
    return r;
  }

 private:
  Vector<Scalar, M> x_;
};

/// Linear interpolation from `start` through each waypoint, segment k taking durations[k] seconds;
/// the last waypoint is held afterwards. Velocity is piecewise constant; the acceleration reported
/// is zero (the velocity steps at the waypoints are not differentiated).
template <typename Scalar, int M>
class PiecewiseLinearPath {
 public:
  using TaskVector = Vector<Scalar, M>;

  PiecewiseLinearPath(const TaskVector& start, std::vector<TaskVector> waypoints,
                      std::vector<Scalar> durations)
      : start_(start), points_(std::move(waypoints)), durations_(std::move(durations)) {
    constexpr const char* where = "ictl::PiecewiseLinearPath";
    detail::require_all_finite(where, "start", start);
    if (points_.empty() || points_.size() != durations_.size()) {
      detail::fail(where, ": needs one duration per waypoint and at least one waypoint, got ",
                   points_.size(), " waypoints and ", durations_.size(), " durations");
    }
    for (std::size_t k = 0; k < points_.size(); ++k) {
      detail::require_all_finite(where, "waypoint", points_[k]);
      detail::require_positive(where, "duration", durations_[k]);
    }
  }

  TaskReference<Scalar, M> at(Scalar t) const {
    TaskReference<Scalar, M> r;
    TaskVector from = start_;
    Scalar t0(0);
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const Scalar T = durations_[k];
      if (t < t0 + T) {
        const Scalar s = t <= t0 ? Scalar(0) : (t - t0) / T;
        r.x = from + s * (points_[k] - from);
        r.xd = (points_[k] - from) / T;
        return r;
      }
      from = points_[k];
      t0 += T;
    }
    r.x = points_.back();
    return r;
  }

  Scalar duration() const {
    Scalar T(0);
    for (Scalar d : durations_) {
      T += d;
    }
    return T;
  }

 private:
  TaskVector start_;
  std::vector<TaskVector> points_;
  std::vector<Scalar> durations_;
};

}  // namespace ictl
