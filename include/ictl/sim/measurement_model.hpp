// Measurement models: what a controller reads at a control tick, given what the plant is. They sit
// between plant and controller in every fixed-period runner (ictl::simulate_sampled,
// ictl::mujoco::run), which call them once per tick, in order. A model of a user's needs
//
//   using State = ...;                        // its memory: a generator, a delay line
//   State initial_state() const;
//   MeasurementType measure(const MeasurementType& truth, State& state) const noexcept;
//
// with MeasurementType = ictl::Measurement<Scalar, N, M>. The continuous formulation (ClosedLoop +
// simulate) has no ticks and measures exactly, as the papers' analyses assume. A pose law's
// reading (ictl::PoseMeasurement) goes through the model as its position part; the contact
// moment is passed as it is (detail::read).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

namespace detail {

/// What a controller reads through `sensor`: the model applied to the position task's part of the
/// truth, any further fields of the controller's reading (a pose law's moment) as they are.
template <class Sensor, class Reading, class State>
Reading read(const Sensor& sensor, const Reading& truth, State& state) noexcept {
  using Base = typename Sensor::MeasurementType;
  Reading m = truth;
  static_cast<Base&>(m) = sensor.measure(static_cast<const Base&>(truth), state);
  return m;
}

}  // namespace detail

/// The plant as it is: the default of every runner.
template <typename Scalar, int N, int M>
struct ExactMeasurement {
  using MeasurementType = Measurement<Scalar, N, M>;
  struct State {};
  State initial_state() const { return {}; }
  MeasurementType measure(const MeasurementType& truth, State& /*state*/) const noexcept {
    return truth;
  }
};

namespace detail {

/// splitmix64 and Box-Muller: a Gaussian stream that is a function of the seed alone, the same on
/// every platform (std::normal_distribution is not), without allocation.
struct GaussianStream {
  std::uint64_t s = 0;
  std::uint64_t next() noexcept {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double gaussian() noexcept {
    const double u1 = (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
    const double u2 = static_cast<double>(next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

}  // namespace detail

/// Settings of ictl::SensorModel; every field has a documented default that changes nothing.
template <typename Scalar, int N, int M>
struct SensorSettings {
  using JointVector = Vector<Scalar, N>;
  using TaskVector = Vector<Scalar, M>;
  JointVector q_noise = JointVector::Zero();   ///< standard deviation of additive noise on q
  JointVector qd_noise = JointVector::Zero();  ///< ... on qd
  TaskVector x_noise = TaskVector::Zero();     ///< ... on x [m]
  TaskVector fe_noise = TaskVector::Zero();    ///< ... on f_e [N]
  /// Encoder resolution: q is rounded to a multiple of it (0: no quantisation).
  JointVector q_resolution = JointVector::Zero();
  TaskVector fe_bias = TaskVector::Zero();  ///< a constant offset of the force sensor [N]
  int delay = 0;                            ///< readings arrive this many control periods late
  std::uint64_t seed = 1;                   ///< the noise is a function of the seed alone
  /// Whether any reading is corrupted (the defaults: none).
  bool any() const {
    return !q_noise.isZero(0) || !qd_noise.isZero(0) || !x_noise.isZero(0) || !fe_noise.isZero(0) ||
           !q_resolution.isZero(0) || !fe_bias.isZero(0) || delay != 0;
  }
};

/// The library's sensor model: per tick, the true reading is corrupted (q: noise, then the
/// encoder's rounding; qd, x: noise; f_e: noise plus bias), then delayed by `delay` ticks (the
/// first reading stands in for the ones before it). qdd (the idealised loop's) passes unchanged. A
/// corruption whose setting is zero is not applied at all, so the zero settings give the exact
/// readings bit for bit. MaxDelay is the capacity of the fixed-size delay line.
template <typename Scalar, int N, int M, int MaxDelay = 32>
class SensorModel {
 public:
  using MeasurementType = Measurement<Scalar, N, M>;
  using Settings = SensorSettings<Scalar, N, M>;

  struct State {
    detail::GaussianStream noise;
    std::array<MeasurementType, MaxDelay + 1> line{};  ///< the last corrupted readings (a ring)
    int head = 0;                                      ///< where the newest is
    bool started = false;
  };

  /// \throws std::invalid_argument for a negative or non-finite setting, or a delay beyond MaxDelay
  explicit SensorModel(const Settings& s) : s_(s) {
    constexpr const char* where = "ictl::SensorModel";
    detail::require_all_non_negative(where, "q_noise", s.q_noise);
    detail::require_all_non_negative(where, "qd_noise", s.qd_noise);
    detail::require_all_non_negative(where, "x_noise", s.x_noise);
    detail::require_all_non_negative(where, "fe_noise", s.fe_noise);
    detail::require_all_non_negative(where, "q_resolution", s.q_resolution);
    detail::require_all_finite(where, "q_noise", s.q_noise);
    detail::require_all_finite(where, "qd_noise", s.qd_noise);
    detail::require_all_finite(where, "x_noise", s.x_noise);
    detail::require_all_finite(where, "fe_noise", s.fe_noise);
    detail::require_all_finite(where, "q_resolution", s.q_resolution);
    detail::require_all_finite(where, "fe_bias", s.fe_bias);
    if (s.delay < 0 || s.delay > MaxDelay) {
      detail::fail(where, ": delay = ", s.delay, " must lie in [0, ", MaxDelay,
                   "] (the MaxDelay of the type)");
    }
  }

  const Settings& settings() const { return s_; }

  State initial_state() const {
    State st;
    st.noise.s = s_.seed;
    return st;
  }

  MeasurementType measure(const MeasurementType& truth, State& st) const noexcept {
    MeasurementType m = truth;
    add_noise(m.q, s_.q_noise, st.noise);
    for (int i = 0; i < N; ++i) {
      if (s_.q_resolution(i) > 0) {
        m.q(i) = s_.q_resolution(i) * std::round(m.q(i) / s_.q_resolution(i));
      }
    }
    add_noise(m.qd, s_.qd_noise, st.noise);
    add_noise(m.x, s_.x_noise, st.noise);
    add_noise(m.fe, s_.fe_noise, st.noise);
    for (int j = 0; j < M; ++j) {
      if (s_.fe_bias(j) != 0) {
        m.fe(j) += s_.fe_bias(j);
      }
    }
    if (s_.delay == 0) {
      return m;
    }
    constexpr int kLine = MaxDelay + 1;
    if (!st.started) {
      st.line.fill(m);  // before the first reading arrives, the first stands in
      st.started = true;
    }
    st.head = (st.head + 1) % kLine;
    st.line[st.head] = m;
    return st.line[(st.head + kLine - s_.delay) % kLine];
  }

 private:
  template <class V, class S>
  static void add_noise(V& v, const S& sigma, detail::GaussianStream& g) noexcept {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (sigma(i) > 0) {
        v(i) += sigma(i) * g.gaussian();
      }
    }
  }

  Settings s_;
};

/// The sensor model of a run as a few numbers, the same level on every joint or axis (the runners
/// of scenarios and arms, the Python module); SensorSettings sets them per axis.
struct SensorLevels {
  double q_noise = 0, qd_noise = 0, x_noise = 0, fe_noise = 0;  ///< standard deviations
  double encoder = 0;  ///< q rounded to multiples of this [rad or m] (0: none)
  double fe_bias = 0;  ///< force-sensor offset on every axis [N]
  int delay = 0;       ///< readings this many periods late
  std::uint64_t seed = 1;
  bool any() const {
    return q_noise > 0 || qd_noise > 0 || x_noise > 0 || fe_noise > 0 || encoder > 0 ||
           fe_bias != 0 || delay > 0;
  }
};

/// The per-axis settings of those levels.
template <int N, int M>
SensorSettings<double, N, M> sensor_settings(const SensorLevels& l) {
  SensorSettings<double, N, M> s;
  s.q_noise.setConstant(l.q_noise);
  s.qd_noise.setConstant(l.qd_noise);
  s.x_noise.setConstant(l.x_noise);
  s.fe_noise.setConstant(l.fe_noise);
  s.q_resolution.setConstant(l.encoder);
  s.fe_bias.setConstant(l.fe_bias);
  s.delay = l.delay;
  s.seed = l.seed;
  return s;
}

/// The SensorModel of those levels.
/// \throws std::invalid_argument for a negative or non-finite level
template <int N, int M>
SensorModel<double, N, M> sensor_model(const SensorLevels& l) {
  return SensorModel<double, N, M>(sensor_settings<N, M>(l));  // validates the levels
}

}  // namespace ictl
