// A reference for an arm's tool point chosen at run time: a hold, waypoints at constant speed, a
// minimum-jerk move or a circle, behind one type. A program (or the Python module) that lets its
// user pick the reference builds one closed loop for all of them, not one per kind.
#pragma once

#include <limits>
#include <variant>
#include <vector>

#include "ictl/trajectories/spatial.hpp"
#include "ictl/trajectories/waypoints.hpp"

namespace ictl {

template <typename Scalar>
class SpaceReference {
 public:
  using TaskVector = Vector<Scalar, 3>;
  using Path = PiecewiseLinearPath<Scalar, 3>;
  using Move = MinimumJerkMove<Scalar, 3>;
  using Circle = Circle3Path<Scalar>;

  SpaceReference(const Path& p) : v_(p) {}    // NOLINT(google-explicit-constructor)
  SpaceReference(const Move& m) : v_(m) {}    // NOLINT(google-explicit-constructor)
  SpaceReference(const Circle& c) : v_(c) {}  // NOLINT(google-explicit-constructor)

  /// x held from t = 0.
  static SpaceReference hold(const TaskVector& x) { return Path::hold(x); }
  /// From `start` through each waypoint at constant speed, then the last one held.
  static SpaceReference waypoints(const TaskVector& start, const std::vector<TaskVector>& points,
                                  const std::vector<Scalar>& durations) {
    return Path(start, points, durations);
  }
  /// The straight line at constant speed (velocity steps at both ends).
  static SpaceReference line(const TaskVector& from, const TaskVector& to, Scalar duration) {
    return Path::line(from, to, duration);
  }
  /// The straight line with the minimum-jerk profile (C^2).
  static SpaceReference move(const TaskVector& from, const TaskVector& to, Scalar duration,
                             Scalar start_time = Scalar(0)) {
    return Move(from, to, duration, start_time);
  }
  /// A circle through `start` about `centre` (Circle3Path).
  static SpaceReference circle(const TaskVector& centre, const TaskVector& normal,
                               const TaskVector& start, Scalar omega, Scalar ramp = Scalar(0)) {
    return Circle(centre, normal, start, omega, ramp);
  }

  TaskReference<Scalar, 3> at(Scalar t) const {
    return std::visit([t](const auto& r) { return r.at(t); }, v_);
  }

  /// When x_d comes to rest for good: the end of the last segment or move, 0 for a hold, infinity
  /// for a circle.
  Scalar rest_time() const {
    if (const auto* p = std::get_if<Path>(&v_)) {
      return p->duration();
    }
    if (const auto* m = std::get_if<Move>(&v_)) {
      return m->duration();
    }
    return std::numeric_limits<Scalar>::infinity();
  }

  /// "hold", "waypoints", "move" or "circle".
  const char* kind() const {
    if (const auto* p = std::get_if<Path>(&v_)) {
      return p->duration() > Scalar(0) ? "waypoints" : "hold";
    }
    return std::holds_alternative<Move>(v_) ? "move" : "circle";
  }

 private:
  std::variant<Path, Move, Circle> v_;
};

}  // namespace ictl
