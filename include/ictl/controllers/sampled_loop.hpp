// The sampled-loop check of a law's velocity feedback (beyond both papers): at a loop period T, is
// the law's damping stable and smooth on this arm, or does it chatter or diverge?
//
// Both laws are continuous-time. Run at a period T with the torque held over each period, the
// fastest mode of a velocity feedback tau = -D(q) qd on the arm's inertia M(q) is the discrete map
// qd_{k+1} = (1 - T lambda) qd_k, lambda the largest eigenvalue of M^-1 D: for T lambda <= 1 it
// decays without a sign change, for 1 < T lambda < 2 it reverses every tick (chatter), and for
// T lambda >= 2 it grows (the linear loop is unstable; a law with bounded terms then cycles
// bang-bang at their bounds). The mass-damper's zero-order-hold loop with a stiffness k is stable
// for k T / 2 < d < 2 m / T (Jury's test on z^2 + (k T^2/2m + d T/m - 2) z + (k T^2/2m - d T/m +
// 1)), so the damping's upper limit is the one a high gain on a light joint breaks.
//
// D(q) is taken from the law itself, by central differences of its command in qd at rest (qd = 0,
// x_d = x, f_e = 0, the law's initial state): whatever the law computes, its linear velocity
// feedback is what is checked, and no equation of the law is written twice. Each damping gain is
// checked on its own (the law evaluated with that gain alone: its term is linear in the gain, so
// the largest stable value is 2 / (T lambda) times its value and the largest smooth one
// 1 / (T lambda) times it), and all of them together. lambda is the largest eigenvalue of
// M^-1 D_s (D_s the symmetric part of D, M the model's inertia), the worst over the
// configurations checked.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ictl/core/linalg.hpp"
#include "ictl/core/math.hpp"
#include "ictl/core/pose.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// What a sampled velocity feedback does at the loop's period.
enum class SampledVerdict {
  smooth,    ///< T lambda <= 1: decays without changing sign
  chatters,  ///< 1 < T lambda < 2: decays, reversing every tick
  unstable   ///< T lambda >= 2: grows (bounded terms cycle at their bounds)
};

/// The worst mode of one damping gain over the configurations checked.
template <typename Scalar, int N>
struct SampledLoopFinding {
  std::string gain;         ///< the gain's name in the law ("K_D", "null_damping", ...)
  Scalar rate = Scalar(0);  ///< T lambda, the largest over the configurations
  int joint = -1;           ///< the joint that moves most in that mode (0-based)
  std::string joint_name;   ///< its name (the model's, or "joint i")
  Vector<Scalar, N> q = Vector<Scalar, N>::Zero();  ///< the configuration of that mode
  Scalar value = Scalar(0);  ///< the gain's value there (its entry for that joint or axis)

  SampledVerdict verdict() const {
    return rate >= Scalar(2)  ? SampledVerdict::unstable
           : rate > Scalar(1) ? SampledVerdict::chatters
                              : SampledVerdict::smooth;
  }
  /// The gain, scaled as a whole, stays stable up to this times its value (exclusive).
  Scalar stable_scale() const { return Scalar(2) / rate; }
  /// ... and smooth up to this times its value.
  Scalar smooth_scale() const { return Scalar(1) / rate; }

  /// "K_D: T lambda = 0.16 on joint 7 (...), smooth; K_D = 60 there, stable below 735, smooth up
  /// to 368" (for gains together: the factor they may be scaled by).
  std::string text() const {
    std::ostringstream os;
    os.precision(4);
    const SampledVerdict v = verdict();
    os << gain << ": T lambda = " << rate << " on " << joint_name << ", "
       << (v == SampledVerdict::smooth     ? "smooth"
           : v == SampledVerdict::chatters ? "CHATTERS (reverses every tick)"
                                           : "UNSTABLE (grows every tick)");
    if (std::isnan(value)) {
      os << "; stable scaled together by less than " << stable_scale() << ", smooth by up to "
         << smooth_scale();
    } else {
      os << "; " << gain << " = " << value << " there, stable below " << value * stable_scale()
         << ", smooth up to " << value * smooth_scale();
    }
    return os.str();
  }
};

template <typename Scalar, int N>
struct SampledLoopReport {
  Scalar period = Scalar(0);
  std::vector<SampledLoopFinding<Scalar, N>> findings;  ///< one per damping gain of the law

  bool stable() const {
    return std::none_of(findings.begin(), findings.end(),
                        [](const auto& f) { return f.verdict() == SampledVerdict::unstable; });
  }
  bool smooth() const {
    return std::all_of(findings.begin(), findings.end(),
                       [](const auto& f) { return f.verdict() == SampledVerdict::smooth; });
  }
  /// One line per finding: its rate, the joint, and the largest stable and smooth values.
  std::string report() const {
    std::ostringstream os;
    os.precision(4);
    os << "at the period T = " << period << " s:";
    for (const auto& f : findings) {
      os << "\n  " << f.text();
    }
    return os.str();
  }
};
/// Where the check looks: `samples` seeded configurations within the model's joint limits (within
/// [-pi, pi] where a joint has none) and any configurations of the user's (e.g. the start).
template <typename Scalar, int N>
struct SampledLoopSettings {
  int samples = 64;
  std::uint64_t seed = 1;
  std::vector<Vector<Scalar, N>> configurations;
};

namespace detail {

template <class T, class = void>
struct has_joint_limits : std::false_type {};
template <class T>
struct has_joint_limits<T, std::void_t<decltype(std::declval<const T&>().lower_limits())>>
    : std::true_type {};
template <class T, class = void>
struct has_joint_names : std::false_type {};
template <class T>
struct has_joint_names<T, std::void_t<decltype(std::declval<const T&>().joint_name(0))>>
    : std::true_type {};

template <class T, class = void>
struct has_inertia : std::false_type {};
template <class T>
struct has_inertia<T, std::void_t<decltype(std::declval<const T&>().inertia(
                          std::declval<typename T::Workspace>()))>> : std::true_type {};

template <class Model>
std::string joint_label(const Model& model, int i) {
  if constexpr (has_joint_names<Model>::value) {
    return "joint " + std::to_string(i + 1) + " (" + model.joint_name(i) + ")";
  } else {
    static_cast<void>(model);
    return "joint " + std::to_string(i + 1);
  }
}

/// The largest lambda of A v = lambda B v (B positive definite) and its v: B = V L V^T, C =
/// B^-1/2 A B^-1/2 symmetric, v = B^-1/2 w for C's top eigenvector w.
template <typename Scalar, int k>
std::pair<Scalar, Vector<Scalar, k>> largest_generalized(const Matrix<Scalar, k, k>& A,
                                                         const Matrix<Scalar, k, k>& B) {
  const auto b = linalg::symmetric_eigen(B);
  const Vector<Scalar, k> inv_root = b.values.cwiseMax(Scalar(0)).cwiseSqrt().cwiseInverse();
  const Matrix<Scalar, k, k> R = b.vectors * inv_root.asDiagonal() * b.vectors.transpose();
  const auto c = linalg::symmetric_eigen(Matrix<Scalar, k, k>(R * A * R));
  return {c.values(k - 1), R * c.vectors.col(k - 1)};
}

}  // namespace detail

/// The configurations of a check: the user's, then `samples` seeded ones within the model's joint
/// limits (within [-pi, pi] where a joint has none).
template <class Model>
std::vector<Vector<typename Model::Scalar, Model::kDof>> sampled_configurations(
    const Model& model, const SampledLoopSettings<typename Model::Scalar, Model::kDof>& settings) {
  using Scalar = typename Model::Scalar;
  constexpr int N = Model::kDof;
  if (settings.samples < 0) {
    detail::fail("ictl::sampled_configurations: samples = ", settings.samples, " must be >= 0");
  }
  std::vector<Vector<Scalar, N>> qs = settings.configurations;
  detail::SplitMix rng(settings.seed);
  for (int s = 0; s < settings.samples; ++s) {
    Vector<Scalar, N> q;
    for (int i = 0; i < N; ++i) {
      Scalar lo = -Scalar(M_PI), hi = Scalar(M_PI);
      if constexpr (detail::has_joint_limits<Model>::value) {
        if (std::isfinite(model.lower_limits()(i)) && std::isfinite(model.upper_limits()(i))) {
          lo = model.lower_limits()(i);
          hi = model.upper_limits()(i);
        }
      }
      q(i) = Scalar(rng.uniform(lo, hi));
    }
    qs.push_back(q);
  }
  return qs;
}

/// The worst sampled mode of `law`'s velocity feedback over the configurations `qs` at `period`,
/// reported under `gain`, with the mode's joint and the task axis it moves most (`axis`); the
/// caller sets the gain's value there (NaN for a combination of gains).
/// \throws std::invalid_argument for a period that is not in (0, longest_period()]
template <class Law>
SampledLoopFinding<typename Law::Scalar, Law::N> sampled_finding(
    const Law& law, const std::string& gain, typename Law::Scalar period,
    const std::vector<Vector<typename Law::Scalar, Law::N>>& qs, int& axis) {
  using Scalar = typename Law::Scalar;
  constexpr int N = Law::N, M = Law::M;
  using JointMatrix = Matrix<Scalar, N, N>;
  if (!valid_period(period)) {
    detail::fail("ictl::sampled_finding: period = ", period, " must lie in (0, ",
                 longest_period<Scalar>(), "] s");
  }
  const auto& model = law.model();
  SampledLoopFinding<Scalar, N> f;
  f.gain = gain;
  f.value = std::numeric_limits<Scalar>::quiet_NaN();
  axis = 0;
  for (const auto& q : qs) {
    const auto ws = model.workspace(q);
    typename Law::MeasurementType m;
    m.q = q;
    m.qd.setZero();
    m.x = model.position(ws);
    m.fe.setZero();
    typename Law::Reference ref;
    ref.x = m.x;
    if constexpr (detail::is_pose_reference<typename Law::Reference>::value) {
      ref.q_d = Eigen::Quaternion<Scalar>(model.orientation(ws));  // at rest on the pose too
    }
    const typename Law::State state = law.initial_state(m);
    // D = -du/dqd at rest, by central differences (every saturation is in its linear part there).
    const Scalar h = Scalar(1e-6);
    JointMatrix D;
    for (int i = 0; i < N; ++i) {
      typename Law::MeasurementType a = m, b = m;
      a.qd(i) = h;
      b.qd(i) = -h;
      D.col(i) = -(law.evaluate(a, ref, state).u - law.evaluate(b, ref, state).u) / (2 * h);
    }
    const auto top = detail::largest_generalized<Scalar, N>(
        JointMatrix(Scalar(0.5) * (D + D.transpose())), JointMatrix(model.inertia(ws)));
    if (period * top.first > f.rate) {
      const Vector<Scalar, N> mode = top.second;
      int joint = 0;
      mode.cwiseAbs().maxCoeff(&joint);
      (Matrix<Scalar, M, N>(model.jacobian(ws)) * mode).cwiseAbs().maxCoeff(&axis);
      f.rate = period * top.first;
      f.joint = joint;
      f.joint_name = detail::joint_label(model, joint);
      f.q = q;
    }
  }
  return f;
}

namespace detail {

/// The law's constructor check when the user gives the loop's period: an unstable sampled loop is
/// rejected, naming the gain, the joint and the largest stable and smooth values; a chattering
/// one is accepted and reported by the law's sampled_loop().
template <typename Scalar, int N>
void require_stable_sampled_loop(const char* where, const SampledLoopReport<Scalar, N>& r) {
  for (const auto& f : r.findings) {
    if (f.verdict() == SampledVerdict::unstable) {
      fail(where, ": the sampled loop at the loop period T = ", r.period, " s is unstable (T ",
           "lambda >= 2, lambda the largest eigenvalue of M^-1 D): ", f.text(),
           ". Lower the gain, run the loop faster, or model the joint's rotor inertia (armature) "
           "if the model leaves it out");
    }
  }
}

}  // namespace detail

}  // namespace ictl
