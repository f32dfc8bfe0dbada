// The slowest and fastest pace of the serve clock (serve.steps_per_second and the
// "speed" command). The clock converts 1 / pace seconds into its integer nanoseconds; a
// pace of 1e-11 steps/s overflowed that conversion and the clock then ticked without a
// pause, burning a core. Both ends are limits of use, not of arithmetic: one step per
// 100 s is slower than anyone watches, and 1000 steps/s is faster than the page can draw.
#pragma once

#include <string>

namespace uavmarl {

inline constexpr double kSlowestStepsPerSecond = 0.01;
inline constexpr double kFastestStepsPerSecond = 1000.0;

// Whether the clock takes STEPS_PER_SECOND (false for NaN).
inline bool steps_per_second_allowed(double steps_per_second) {
  return steps_per_second >= kSlowestStepsPerSecond && steps_per_second <= kFastestStepsPerSecond;
}

// "[0.01, 1000]", for messages.
inline std::string steps_per_second_range() { return "[0.01, 1000]"; }

}  // namespace uavmarl
