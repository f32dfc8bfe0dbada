// A VecEnv's whole state in a checkpoint group: every environment mid-episode (UAVs,
// tasks, inventories, what each UAV knows of the others, RNG, counters, the episode's
// metrics so far) and each environment's episode counter, so that stepping a restored
// VecEnv gives bit-for-bit what the original would have given.
#pragma once

#include "core/env/vec_env.h"
#include "core/io/location.h"

namespace uavmarl {

void save_vec_env_state(h5::Location group, const VecEnv& envs);
// Throws UsageError when GROUP was written for another number of environments, fleet
// size or environment configuration; RunError when it is damaged.
void load_vec_env_state(h5::Location group, VecEnv& envs);

}  // namespace uavmarl
