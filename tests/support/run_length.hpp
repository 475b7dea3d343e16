// Long property runs (V along seconds of RK4) are shortened in the sanitizer build, where they
// cost 20 times as much: the sanitizers need the code run, not the whole run, and the property
// itself is held over the full length in the regular build (scripts/test.sh).
#pragma once

namespace ictl_support {

#ifdef ICTL_UNDER_SANITIZER
inline constexpr bool kShortRuns = true;
#else
inline constexpr bool kShortRuns = false;
#endif

/// `seconds` in the regular build, a quarter of it under the sanitizers.
inline constexpr double run_length(double seconds) { return kShortRuns ? seconds / 4 : seconds; }

}  // namespace ictl_support
