#include "core/eval/trajectory.h"

namespace uavmarl {

void Trajectory::record_decision(const Env& env, std::span<const int8_t> chosen) {
  for (const Uav& uav : env.uavs()) {
    positions.push_back(static_cast<int16_t>(uav.cell.x));
    positions.push_back(static_cast<int16_t>(uav.cell.y));
    payload.push_back(static_cast<int8_t>(uav.payload));
  }
  actions.insert(actions.end(), chosen.begin(), chosen.end());
  ++steps;
}

void Trajectory::record_outcome(std::span<const float> step_rewards) {
  rewards.insert(rewards.end(), step_rewards.begin(), step_rewards.end());
}

}  // namespace uavmarl
