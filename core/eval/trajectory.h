// A recorded episode (results/README.md, /eval/trajectories/<episode>): per step t, where each
// UAV was and what it carried when it chose actions[t], and the reward it got for it;
// plus the table of every task of the episode.
#pragma once

#include <cstdint>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {

struct Trajectory {
  int episode = 0;
  int fleet_size = 0;
  int steps = 0;
  std::vector<int16_t> positions;  // [steps, fleet, 2] cell x, y
  std::vector<int8_t> actions;     // [steps, fleet]
  std::vector<float> rewards;      // [steps, fleet]
  std::vector<int8_t> payload;     // [steps, fleet] units
  std::vector<TaskRecord> tasks;

  // Appends the state before a step; call record_outcome() after it.
  void record_decision(const Env& env, std::span<const int8_t> chosen);
  void record_outcome(std::span<const float> step_rewards);
};

}  // namespace uavmarl
