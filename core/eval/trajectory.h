// A recorded episode (results/README.md, /eval/trajectories/<episode>), a complete account of it:
// per step t, the state in which actions[t] was chosen (positions, payload, battery, clinic
// inventories, and the observation each UAV acted on), the actions, and their outcome (the
// reward of each UAV, also split by reward row); the state after the last step; and the
// table of every task of the episode. Layout, with T steps, N UAVs, H clinics, D the
// observation size and K = kRewardRowCount:
//   positions [T, N, 2] int16     actions [T, N] int8        payload [T, N] int8
//   battery_wh [T, N] float32     inventory [T, H] float32   observations [T, N, D] float32
//   rewards [T, N] float32        reward_rows [T, N, K] float32 (sums to rewards over K)
//   final_state/: positions [N, 2], payload [N], battery_wh [N], task_id [N], grounded [N],
//     inventory [H], tasks (the active tasks), attributes step, terminated, truncated, success
//   tasks: one row per task created
// Only the episodes being recorded pay for any of it: evaluate() passes no Trajectory for
// the others, and begin() reserves an episode's worth of rows up front.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/env/env.h"
#include "core/env/observation_layout.h"

namespace uavmarl {

// The state after an episode's last step.
struct FinalState {
  int step = 0;
  StepResult end;
  std::vector<int16_t> positions;  // [fleet, 2]
  std::vector<int8_t> payload;     // [fleet]
  std::vector<float> battery_wh;   // [fleet]
  std::vector<int32_t> task_id;    // [fleet], -1 none
  std::vector<uint8_t> grounded;   // [fleet], 0 or 1
  std::vector<float> inventory;    // [clinics] units
  std::vector<Task> tasks;         // active (pending or held), creation order
};

struct Trajectory {
  int episode = 0;
  int fleet_size = 0;
  int clinics = 0;
  int observation_size = 0;
  int steps = 0;
  std::string observation_layout;   // observation_layout(config)
  std::vector<int16_t> positions;   // [steps, fleet, 2] cell x, y
  std::vector<int8_t> actions;      // [steps, fleet]
  std::vector<float> rewards;       // [steps, fleet]
  std::vector<int8_t> payload;      // [steps, fleet] units
  std::vector<float> battery_wh;    // [steps, fleet]
  std::vector<float> inventory;     // [steps, clinics] units
  std::vector<float> observations;  // [steps, fleet, observation_size]
  std::vector<float> reward_rows;   // [steps, fleet, kRewardRowCount]
  FinalState final_state;
  std::vector<TaskRecord> tasks;

  // Clears the recording and sizes it for an episode of ENV (call after its reset).
  void begin(const Env& env);
  // Appends the state before a step, the observations the policy was given and the
  // actions it chose; call record_outcome() after the step.
  void record_decision(const Env& env, std::span<const float> step_observations,
                       std::span<const int8_t> chosen);
  void record_outcome(const Env& env, std::span<const float> step_rewards);
  // After the last step: the final state and the task table.
  void record_end(const Env& env, const StepResult& end);
};

}  // namespace uavmarl
