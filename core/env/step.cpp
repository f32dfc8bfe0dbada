// The step, in one place: the phases of core/env/RULES.md section 4 in their order, each a
// function of the Sim (core/env/phases.h), with the `bench env` phase timer read after
// each. Env::step (env.cpp) checks its arguments and calls step_sim.
#include "core/env/step.h"

#include <algorithm>

#include "core/env/phases.h"

namespace uavmarl {
namespace {

void lap(StepPhaseTimer* timer, StepPhase phase) {
  if (timer) timer->lap(phase);
}

}  // namespace

StepResult step_sim(Sim& sim, std::span<const int8_t> actions, std::span<float> rewards,
                    StepPhaseTimer* timer) {
  if (timer) timer->start();
  begin_step(sim);  // 1
  lap(timer, StepPhase::kPrepare);
  move_uavs(sim, actions);  // 2
  lap(timer, StepPhase::kMove);
  check_deadlines(sim);  // 4, before service (the 2026-12-16 correction)
  lap(timer, StepPhase::kDeadlines);
  const bool serviced = serve_uavs(sim);  // 3
  lap(timer, StepPhase::kService);
  update_inventories(sim);  // 5
  lap(timer, StepPhase::kInventories);
  arrive(sim);  // 6
  lap(timer, StepPhase::kArrivals);
  communicate(sim);  // 7
  lap(timer, StepPhase::kCommunication);
  sim.state.last = end_step(sim);  // 8
  lap(timer, StepPhase::kRewards);
  record_step(sim, serviced, rewards);
  lap(timer, StepPhase::kMetrics);
  return sim.state.last;
}

void begin_step(Sim& sim) {
  ++sim.state.step;
  std::fill(sim.scratch.rewards.begin(), sim.scratch.rewards.end(), 0.0);
  std::fill(sim.scratch.reward_rows.begin(), sim.scratch.reward_rows.end(), 0.0);
  count_pending_by_depot(sim);  // the state s the step starts from
  if (sim.config.reward.shaping == Shaping::kPotential) {
    for (int i = 0; i < sim.fleet_size; ++i) sim.scratch.potential_before[i] = potential(sim, i);
  }
}

namespace {

StepResult check_end(const Sim& sim) {
  StepResult result;
  bool anyone_holds = false;
  bool all_grounded = true;
  for (const Uav& uav : sim.state.uavs) {
    anyone_holds |= uav.task_id >= 0;
    all_grounded &= uav.grounded;
  }
  if (sim.state.metrics.delivered >= sim.config.tasks_to_complete && !anyone_holds) {
    result.terminated = true;
    result.success = true;
  } else if (all_grounded) {
    result.terminated = true;
  }
  result.truncated = !result.terminated && sim.state.step >= sim.config.max_steps;
  return result;
}

void add_row_metrics(Sim& sim) {
  const double* row = sim.scratch.reward_rows.data();
  for (int i = 0; i < sim.fleet_size; ++i, row += kRewardRowCount) {
    for (int k = 0; k < kRewardRowCount; ++k) sim.state.metrics.reward_by_row[k] += row[k];
    sim.state.metrics.holding_steps += sim.state.uavs[i].task_id >= 0 ? 1 : 0;
    sim.state.metrics.idle_steps += sim.scratch.stayed[i];
  }
}

void record_episode_end(Sim& sim) {
  EpisodeMetrics& metrics = sim.state.metrics;
  metrics.success = sim.state.last.success;
  metrics.terminated = sim.state.last.terminated;
  metrics.truncated = sim.state.last.truncated;
  metrics.active_at_end = static_cast<int>(sim.state.tasks.size());
  metrics.delivered_per_uav_min = sim.state.uavs.front().delivered;
  metrics.delivered_per_uav_max = sim.state.uavs.front().delivered;
  for (const Uav& uav : sim.state.uavs) {
    metrics.delivered_per_uav_min = std::min(metrics.delivered_per_uav_min, uav.delivered);
    metrics.delivered_per_uav_max = std::max(metrics.delivered_per_uav_max, uav.delivered);
  }
}

}  // namespace

StepResult end_step(Sim& sim) {
  count_pending_by_depot(sim);               // pending after this step's arrival
  const StepResult result = check_end(sim);  // termination decides Phi(s') = 0
  if (sim.config.reward.shaping == Shaping::kPotential) {
    add_potential_shaping(sim, result.terminated);
  } else {
    add_proximity_rewards(sim);
  }
  return result;
}

void record_step(Sim& sim, bool serviced, std::span<float> rewards) {
  sim.state.metrics.steps = sim.state.step;
  sim.state.metrics.mission_time_s += sim.config.step_s() + (serviced ? sim.config.service_s : 0.0);
  for (int i = 0; i < sim.fleet_size; ++i) {
    rewards[i] = static_cast<float>(sim.scratch.rewards[i]);
    sim.state.metrics.episode_return += sim.scratch.rewards[i];
  }
  add_row_metrics(sim);
  if (sim.state.last.done()) record_episode_end(sim);
}

}  // namespace uavmarl
