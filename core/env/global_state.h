// The global state a centralised critic reads (MAPPO, algorithms/README.md "mappo"), written
// relative to one UAV straight into the caller's buffer: float32, coordinates divided by
// the grid size as in the observation (observation.cpp). Layout, global_state_size floats:
//   every UAV in id order, 5 each:  x / width, y / height, payload / payload_max,
//                                   holds-task (0/1), battery_wh / battery capacity
//   tasks.max_active task slots, 10 each, the active tasks in creation order then zeros:
//                                   exists (1), source dx / width, dy / height, target
//                                   dx / width, dy / height (relative to UAV `uav`),
//                                   urgency one-hot (critical, urgent, standard),
//                                   remaining steps (deadline - t) / deadline(standard),
//                                   held (0/1)
//   t / max_steps (1)
// Free functions over Env's public accessors; nothing allocates.
#pragma once

#include "core/env/env.h"

namespace uavmarl {

inline constexpr int kGlobalUavFloats = 5;
inline constexpr int kGlobalTaskFloats = 10;

// 5 fleet_size + 10 max_active + 1.
int global_state_size(const EnvConfig& config);

// Writes global_state_size(env.config()) floats to OUT, the task offsets relative to UAV
// UAV.
void write_global_state(const Env& env, int uav, float* out);

}  // namespace uavmarl
