// True bounds of every float of an observation (core/env/RULES.md section 7) and of the
// global state (global_state.h), derived from the configuration alone, for spaces that
// promise them (the Python module's observation and state Boxes). Each bound is computed
// with the float operations the writer uses (observation.cpp, global_state.cpp), so a
// written value never lies outside it by a rounding; every interval holds 0, the value of
// a zero-filled slot.
//
//   offsets dx, dy          |dx| <= (width - 1), |dy| <= (height - 1), in the offset unit
//   x, y                    [0, (width - 1) / width], [0, (height - 1) / height]
//   fractions, flags, ages  [0, 1] (payload, battery, urgency one-hot, t / max_steps ...)
//   a pending task's        [0, max deadline / standard deadline]: a pending task past its
//   remaining               deadline has expired before anyone observes it (section 4)
//   a held task's remaining [(min deadline - max_steps) / standard deadline, max deadline /
//                           standard deadline]: created at t >= 0, observed at t <= max_steps
//   mission progress        [0, (quota - 1 + N) / quota] with the wind-down (no pickup once
//                           the quota is delivered), [0, N max_steps / quota] without
#pragma once

#include <vector>

#include "core/env/env_config.h"

namespace uavmarl {

struct FloatBounds {
  std::vector<float> low, high;
};

// Env::observation_size(config) floats each.
FloatBounds observation_bounds(const EnvConfig& config);

// global_state_size(config) floats each.
FloatBounds global_state_bounds(const EnvConfig& config);

}  // namespace uavmarl
