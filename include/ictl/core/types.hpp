// Fixed-size vocabulary shared by models, controllers, environments and the simulator.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace ictl {

template <typename Scalar, int Rows>
using Vector = Eigen::Matrix<Scalar, Rows, 1>;

template <typename Scalar, int Rows, int Cols>
using Matrix = Eigen::Matrix<Scalar, Rows, Cols>;

/// What a controller may read in one control tick: joint state, end-effector position and contact
/// force as measured, and (only for the idealised loop of the stability proofs) joint acceleration.
template <typename Scalar, int N, int M>
struct Measurement {
  Vector<Scalar, N> q = Vector<Scalar, N>::Zero();    ///< joint positions [rad or m]
  Vector<Scalar, N> qd = Vector<Scalar, N>::Zero();   ///< joint velocities
  Vector<Scalar, N> qdd = Vector<Scalar, N>::Zero();  ///< joint accelerations (ideal loop only)
  Vector<Scalar, M> x = Vector<Scalar, M>::Zero();    ///< end-effector position [m]
  Vector<Scalar, M> fe = Vector<Scalar, M>::Zero();   ///< force exerted on the environment [N]
};

/// Desired task-space motion at one instant: position and its first two time derivatives.
template <typename Scalar, int M>
struct TaskReference {
  Vector<Scalar, M> x = Vector<Scalar, M>::Zero();
  Vector<Scalar, M> xd = Vector<Scalar, M>::Zero();
  Vector<Scalar, M> xdd = Vector<Scalar, M>::Zero();
};

/// Outcome of one control evaluation (the policy is in docs/reliability.md):
enum class ControlStatus {
  ok,                 ///< the law as written
  singular_jacobian,  ///< J^ near singular: the law with a damped inverse; the state still advances
  invalid_measurement,  ///< a non-finite or absurd reading: safe command, the state frozen
  non_finite,           ///< the law produced a non-finite value: safe command, the state frozen
  invalid_period  ///< the tick's dt is not a period (ictl::step): the law's command, the state held
};

/// The longest tick ictl::step accepts [s]: a torque loop slower than 1 Hz is a stalled loop, and a
/// longer step would carry the controller's state (and a rate limit's allowance) that far.
template <typename Scalar>
constexpr Scalar longest_period() {
  return Scalar(1);
}

/// dt is a period a tick can have: 0 < dt <= longest_period() (false for NaN).
template <typename Scalar>
bool valid_period(Scalar dt) noexcept {
  return dt > Scalar(0) && dt <= longest_period<Scalar>();
}

/// Readings beyond these magnitudes are treated as sensor faults, like NaN and Inf.
template <typename Scalar>
struct MeasurementBounds {
  Scalar q = Scalar(1e3);    ///< |q_i| [rad or m]
  Scalar qd = Scalar(1e3);   ///< |qd_i| [rad/s or m/s]
  Scalar qdd = Scalar(1e6);  ///< |qdd_i| [rad/s^2 or m/s^2], where the law reads qdd
  Scalar x = Scalar(1e3);    ///< |x_j| [m]
  Scalar fe = Scalar(1e6);   ///< |f_ej| [N]
};

namespace detail {

/// A tick with an invalid period is reported unless the law already reported a fault (whose safe
/// command and frozen state stand).
inline ControlStatus with_period_fault(ControlStatus s) noexcept {
  return s == ControlStatus::ok || s == ControlStatus::singular_jacobian
             ? ControlStatus::invalid_period
             : s;
}

/// True when `t.constrain(s)` is valid for a const T and an S&: a controller (or a closed loop)
/// with a projection of its state, which ictl::step and ictl::simulate apply after every step.
template <class T, class S, class = void>
struct has_constrain : std::false_type {};
template <class T, class S>
struct has_constrain<T, S,
                     std::void_t<decltype(std::declval<const T&>().constrain(std::declval<S&>()))>>
    : std::true_type {};

/// True when a model's certified bounds hold only over a range of q (`bounds_range()`, as a chain
/// with prismatic joints gives); a model without it has bounds for every q.
template <class T, class = void>
struct has_bounds_range : std::false_type {};
template <class T>
struct has_bounds_range<T, std::void_t<decltype(std::declval<const T&>().bounds_range())>>
    : std::true_type {};

/// True when `t.tick(m, r, s, dt)` is valid: a controller that advances its own state over a tick
/// (ictl::RateLimited), which ictl::step then calls instead of evaluate and forward Euler.
template <class T, class = void>
struct has_tick : std::false_type {};
template <class T>
struct has_tick<T, std::void_t<decltype(std::declval<const T&>().tick(
                       std::declval<const typename T::MeasurementType&>(),
                       std::declval<const typename T::Reference&>(),
                       std::declval<typename T::State&>(), std::declval<typename T::Scalar>()))>>
    : std::true_type {};

/// `target` moved at most step_i from `last` in each component, and exactly `target` where it is
/// within reach (no rounding of last + (target - last), so a clamp that did not act is seen not
/// to have acted). The rate limits of the library and of the baselines, and libfranka's limitRate.
template <class V>
V step_towards(const V& target, const V& last, const V& step) noexcept {
  V out = target;
  for (Eigen::Index i = 0; i < target.size(); ++i) {
    const auto d = target(i) - last(i);
    if (d > step(i)) {
      out(i) = last(i) + step(i);
    } else if (d < -step(i)) {
      out(i) = last(i) - step(i);
    }
  }
  return out;
}

/// A controller whose command excludes gravity, the robot adding it (kGravityByRobot = true: the
/// baselines of Franka's examples, ictl::GravityByRobot); the library's laws include g(q).
template <class C, class = void>
struct gravity_by_robot : std::false_type {};
template <class C>
struct gravity_by_robot<C, std::void_t<decltype(C::kGravityByRobot)>>
    : std::bool_constant<C::kGravityByRobot> {};

/// True when a controller's output carries `u_law`, its command before its own clip or clamp
/// (ictl::RateLimited, the adaptive law, the baselines).
template <class T, class = void>
struct has_u_law : std::false_type {};
template <class T>
struct has_u_law<T, std::void_t<decltype(std::declval<const T&>().u_law)>> : std::true_type {};

/// A controller's command before its own clip or clamp: u_law where the output has it, else u.
template <class Output>
const auto& law_command(const Output& out) noexcept {
  if constexpr (has_u_law<Output>::value) {
    return out.u_law;
  } else {
    return out.u;
  }
}

// Both checks run on every evaluation of a law: written without branches (and without Eigen's
// allFinite, which costs ~30 ns on a 19-vector), so the good path pays a few cycles.

/// |v_i| <= bound for every i (false for NaN and Inf too).
template <typename Derived, typename Scalar>
bool within(const Eigen::MatrixBase<Derived>& v, Scalar bound) {
  bool ok = true;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    ok &= std::abs(v(i)) <= bound;
  }
  return ok;
}

/// Every component finite: v_i - v_i is 0 for a finite v_i and NaN otherwise, and Eigen sums the
/// differences in SIMD packets.
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& v) {
  if (v.size() == 0) {
    return true;
  }
  return (v.array() - v.array()).sum() == 0;
}

/// A x for a fixed-size A that may have no columns (a model with no uncertain translation):
/// zero then, as Eigen's product over an empty inner dimension offsets a null pointer.
template <class DA, class DX>
Vector<typename DA::Scalar, DA::RowsAtCompileTime> product(const Eigen::MatrixBase<DA>& A,
                                                           const Eigen::MatrixBase<DX>& x) {
  if constexpr (DA::ColsAtCompileTime == 0) {
    return Vector<typename DA::Scalar, DA::RowsAtCompileTime>::Zero();
  } else {
    return A * x;
  }
}

/// Every one of the checks, each evaluated (they are arguments): no short circuit, so no branch.
template <class... Checks>
constexpr bool all_of(Checks... checks) {
  return (true & ... & checks);
}

}  // namespace detail

}  // namespace ictl
