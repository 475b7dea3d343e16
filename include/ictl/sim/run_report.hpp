// What a run's trace says that no exception reports: torque-rate bursts that reverse sample after
// sample (chatter), and an error the law should drive to zero growing instead. Fed sample by
// sample by the scenario summaries and by a user's own runs (examples/urdf_arm.cpp); for analysis,
// not the real-time path.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

#include "ictl/core/types.hpp"

namespace ictl {

/// The torque rate of a run between consecutive logged samples: its largest |du_i/dt| and joint
/// (1-based), and chatter: bursts beyond `burst` [N m/s] that reverse sign sample after sample,
/// the signature of a sampled loop cycling at its bounds (docs/theory.md, "The sampled loop"). A
/// sample is chattering on joint i from the third alternating burst in a row on; a run chatters
/// when more than 1 % of its samples do on some joint.
template <int N>
struct TorqueRate {
  Vector<double, N> last = Vector<double, N>::Zero();
  double t_last = std::numeric_limits<double>::quiet_NaN(), worst = 0;
  int joint = 0;
  double burst = 1000;  ///< |du/dt| beyond which a step counts (a typical robot's rate limit)
  std::array<std::size_t, N> chattering{};  ///< samples chattering, per joint
  std::size_t samples = 0;
  void add(double t, const Vector<double, N>& u) {
    if (!std::isnan(t_last) && t > t_last) {
      ++samples;
      for (int i = 0; i < N; ++i) {
        const double du = u(i) - last(i), rate = std::abs(du) / (t - t_last);
        if (rate > worst) {
          worst = rate;
          joint = i + 1;
        }
        const bool is_burst = rate > burst;
        streak_[i] = !is_burst ? 0 : (du * last_du_(i) < 0 ? streak_[i] + 1 : 1);
        chattering[i] += streak_[i] >= 3;
        last_du_(i) = is_burst ? du : 0.0;
      }
    }
    last = u;
    t_last = t;
  }
  /// The largest share of chattering samples over the joints, and that joint (1-based; 0: none).
  double chatter_fraction() const {
    return samples ? static_cast<double>(*std::max_element(chattering.begin(), chattering.end())) /
                         static_cast<double>(samples)
                   : 0.0;
  }
  int chatter_joint() const {
    const auto it = std::max_element(chattering.begin(), chattering.end());
    return *it > 0 ? static_cast<int>(it - chattering.begin()) + 1 : 0;
  }
  bool chatters() const { return chatter_fraction() > 0.01; }
  std::string report() const {
    char buf[256];
    std::snprintf(buf, sizeof buf, "largest |du_i/dt| between samples %.4g N m/s (joint %d); %s",
                  worst, joint, chatters() ? "CHATTER" : "no chatter");
    std::string r = buf;
    if (chatter_joint() > 0) {
      std::snprintf(buf, sizeof buf,
                    " (%.3g %% of the samples on joint %d reverse beyond %g N m/s tick after tick)",
                    100 * chatter_fraction(), chatter_joint(), burst);
      r += buf;
    }
    return r;
  }

 private:
  std::array<int, N> streak_{};
  Vector<double, N> last_du_ = Vector<double, N>::Zero();
};

/// Growth of an error the law drives to zero (the adaptive law's impedance error xi~): its largest
/// norm over the last quarter of the run against the largest over (10 %, 35 %] of it (after the
/// start's transient), with a floor of 1 mm below which an error does not count as grown. A run
/// whose error grows 10-fold is reported as growing: a sampled loop that diverges without the state
/// leaving the simulator's divergence bound.
struct ErrorGrowth {
  double duration = 0;
  double early = 0, late = 0;
  double floor = 1e-3;
  const char* name = "|xi~|";  ///< what the error is, for the report
  void add(double t, double e) {
    if (t > 0.1 * duration && t <= 0.35 * duration) {
      early = std::max(early, e);
    }
    if (t >= 0.75 * duration) {
      late = std::max(late, e);
    }
  }
  double factor() const { return late / std::max(early, floor); }
  bool growing() const { return factor() > 10; }
  std::string report() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s %.3g m early, %.3g m late (x%.3g): %s", name, early, late,
                  factor(), growing() ? "GROWING" : "not growing");
    return buf;
  }
};

/// How a run ended: the time and state component where it diverged, if it did.
struct RunEnd {
  bool diverged = false;
  double t = std::numeric_limits<double>::quiet_NaN();  ///< when (diverged runs)
  std::string what;                                     ///< the divergence message
};

}  // namespace ictl
