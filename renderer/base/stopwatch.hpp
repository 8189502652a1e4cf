#pragma once
// The one way Orbit times its stages (--timings): milliseconds on the steady clock.

#include <chrono>

namespace orbit::base {

using Clock = std::chrono::steady_clock;

/// Milliseconds from `start` to now.
inline double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Milliseconds from `start` to `end`.
inline double millisecondsBetween(Clock::time_point start, Clock::time_point end) {
  return std::chrono::duration<double, std::milli>(end - start).count();
}

}  // namespace orbit::base
