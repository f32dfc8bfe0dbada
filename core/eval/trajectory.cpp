#include "core/eval/trajectory.h"

#include <algorithm>

namespace uavmarl {

void Trajectory::begin(const Env& env) {
  fleet_size = env.fleet_size();
  clinics = static_cast<int>(env.scenario().clinics().size());
  observation_size = env.observation_size();
  observation_layout = uavmarl::observation_layout(env.config());
  steps = 0;
  const auto rows = static_cast<size_t>(std::max(env.config().max_steps, 1));
  const auto uav_rows = rows * static_cast<size_t>(fleet_size);
  positions.clear();
  positions.reserve(2 * uav_rows);
  actions.clear();
  actions.reserve(uav_rows);
  payload.clear();
  payload.reserve(uav_rows);
  rewards.clear();
  rewards.reserve(uav_rows);
  battery_wh.clear();
  battery_wh.reserve(uav_rows);
  inventory.clear();
  inventory.reserve(rows * static_cast<size_t>(clinics));
  observations.clear();
  observations.reserve(uav_rows * static_cast<size_t>(observation_size));
  reward_rows.clear();
  reward_rows.reserve(uav_rows * kRewardRowCount);
  final_state = FinalState{};
  tasks.clear();
}

void Trajectory::record_decision(const Env& env, std::span<const float> step_observations,
                                 std::span<const int8_t> chosen) {
  for (const Uav& uav : env.uavs()) {
    positions.push_back(static_cast<int16_t>(uav.cell.x));
    positions.push_back(static_cast<int16_t>(uav.cell.y));
    payload.push_back(static_cast<int8_t>(uav.payload));
    battery_wh.push_back(static_cast<float>(uav.battery_wh));
  }
  for (int h = 0; h < clinics; ++h) inventory.push_back(static_cast<float>(env.inventory(h)));
  observations.insert(observations.end(), step_observations.begin(), step_observations.end());
  actions.insert(actions.end(), chosen.begin(), chosen.end());
  ++steps;
}

void Trajectory::record_outcome(const Env& env, std::span<const float> step_rewards) {
  rewards.insert(rewards.end(), step_rewards.begin(), step_rewards.end());
  for (const double r : env.step_reward_rows()) reward_rows.push_back(static_cast<float>(r));
}

void Trajectory::record_end(const Env& env, const StepResult& end) {
  FinalState& f = final_state;
  f.step = env.step_count();
  f.end = end;
  for (const Uav& uav : env.uavs()) {
    f.positions.push_back(static_cast<int16_t>(uav.cell.x));
    f.positions.push_back(static_cast<int16_t>(uav.cell.y));
    f.payload.push_back(static_cast<int8_t>(uav.payload));
    f.battery_wh.push_back(static_cast<float>(uav.battery_wh));
    f.task_id.push_back(uav.task_id);
    f.grounded.push_back(uav.grounded ? 1 : 0);
  }
  for (int h = 0; h < clinics; ++h) f.inventory.push_back(static_cast<float>(env.inventory(h)));
  f.tasks.assign(env.active_tasks().begin(), env.active_tasks().end());
  tasks = env.task_log();
}

}  // namespace uavmarl
