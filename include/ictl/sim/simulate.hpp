// Fixed-step simulation loop: RK4 over a system's packed state, samples handed to an observer only
// at step boundaries, on a fixed logging grid.
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/sim/rk4.hpp"

namespace ictl {

struct SimulationSettings {
  double step = 1e-4;        ///< integration step h [s]
  double duration = 10.0;    ///< simulated time [s]
  double log_period = 1e-3;  ///< observer called every log_period, or every step if h > log_period
  double divergence_bound = 1e8;  ///< a state component beyond this magnitude counts as diverged
};

/// Thrown when the integrated state stops being finite or grows beyond the divergence bound.
class SimulationDiverged : public std::runtime_error {
 public:
  SimulationDiverged(double t, int index, const std::string& name = "", double value = NAN)
      : std::runtime_error(message(t, index, name, value)), time_(t), index_(index), name_(name) {}
  double time() const { return time_; }
  int index() const { return index_; }
  const std::string& variable() const { return name_; }

 private:
  static std::string message(double t, int index, const std::string& name, double value) {
    std::ostringstream os;
    os << "ictl::simulate: the state diverged at t = " << t << " s: ";
    if (!name.empty()) {
      os << name << " (component " << index << ")";
    } else {
      os << "component " << index;
    }
    os << " = " << value;
    return os.str();
  }
  double time_;
  int index_;
  std::string name_;
};

namespace detail {

struct StepGrid {
  std::int64_t steps = 0;
  std::int64_t log_every = 1;
};

inline StepGrid make_grid(const SimulationSettings& s) {
  constexpr const char* where = "ictl::simulate";
  require_positive(where, "step", s.step);
  require_non_negative(where, "duration", s.duration);
  require_positive(where, "log_period", s.log_period);
  require_positive(where, "divergence_bound", s.divergence_bound);
  StepGrid g;
  const double n = s.duration / s.step;
  g.steps = std::llround(n);
  if (std::abs(n - static_cast<double>(g.steps)) > 1e-6 * std::max(1.0, n)) {
    fail(where, ": duration = ", s.duration, " must be a whole number of steps of ", s.step);
  }
  if (s.step < s.log_period) {
    const double r = s.log_period / s.step;
    g.log_every = std::llround(r);
    if (std::abs(r - static_cast<double>(g.log_every)) > 1e-6 * r) {
      fail(where, ": log_period = ", s.log_period, " must be a whole number of steps of ", s.step);
    }
  }
  return g;
}

template <class System, class = void>
struct has_state_name : std::false_type {};
template <class System>
struct has_state_name<System, std::void_t<decltype(std::declval<const System&>().state_name(0))>>
    : std::true_type {};

/// Throws SimulationDiverged if a component of x is not finite or beyond bound; names it when the
/// system can (ClosedLoop::state_name).
template <class System, class State>
void check_state(const System& system, const State& x, double t, double bound) {
  for (int i = 0; i < x.size(); ++i) {
    if (!(std::abs(x(i)) <= bound)) {
      std::string name;
      if constexpr (has_state_name<System>::value) {
        name = system.state_name(i);
      }
      throw SimulationDiverged(t, i, name, x(i));
    }
  }
}

}  // namespace detail

/// Integrates `system.derivative(t, x)` from x0 at t = 0 with fixed-step RK4 and calls
/// `observer(t, x)` at t = 0 and on every logging instant, at step boundaries only (never inside
/// an RK4 stage). Throws SimulationDiverged when the state becomes non-finite. Returns the final
/// state.
template <class System, class State, class Observer>
State simulate(const System& system, const State& x0, const SimulationSettings& settings,
               Observer&& observer) {
  const detail::StepGrid grid = detail::make_grid(settings);
  const double h = settings.step;
  auto f = [&system](double t, const State& x) -> State { return system.derivative(t, x); };
  State x = x0;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * h;  // no accumulated rounding in t
    detail::check_state(system, x, t, settings.divergence_bound);
    if (k % grid.log_every == 0 || k == grid.steps) {
      observer(t, x);
    }
    if (k == grid.steps) {
      break;
    }
    x = rk4_step(f, t, x, h);
    if constexpr (detail::has_constrain<System, State>::value) {
      system.constrain(x);  // e.g. the controller's box of its estimates
    }
  }
  return x;
}

}  // namespace ictl
