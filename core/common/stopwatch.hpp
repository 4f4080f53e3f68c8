#pragma once
// Durations of the pipeline's timings (trial.json "timings_s", VerifyTimings, PlanTimings):
// the steady clock, in seconds.

#include <chrono>

namespace gv2r::core {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed on the steady clock since `start`.
inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace gv2r::core
