// Construction, reset, the step sequence and the end of an episode (core/env/RULES.md
// sections 2, 4 and 6). The phases themselves live in env_moves.cpp, env_service.cpp,
// env_tasks.cpp and env_comm.cpp; the observation in observation.cpp.
#include "core/env/env.h"

#include "core/env/observation_layout.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavmarl {

Env::Env(const EnvConfig& config, std::shared_ptr<const Scenario> scenario)
    : config_(config), scenario_(std::move(scenario)) {
  fleet_size_ = config_.fleet_size;
  obs_size_ = observation_size(config_);
  const double range_cells = config_.comm_range_m / config_.cell_m;
  comm_range_cells_sq_ = range_cells * range_cells;
  const auto clinics = scenario_->clinics().size();
  const auto cells = static_cast<size_t>(scenario_->width()) * scenario_->height();
  state_.uavs.resize(fleet_size_);
  state_.tasks.reserve(config_.max_active);
  state_.inventory.resize(clinics);
  state_.restock_open.resize(clinics);
  waiting_patients_.resize(clinics);
  pending_by_depot_.resize(scenario_->depots().size());
  pending_depot_cells_.resize(scenario_->depots().size());
  state_.known.resize(static_cast<size_t>(fleet_size_) * fleet_size_);
  rewards_.resize(fleet_size_);
  step_rows_.resize(static_cast<size_t>(fleet_size_) * kRewardRowCount);
  potential_before_.resize(fleet_size_);
  permutation_.resize(fleet_size_);
  cell_stamp_.assign(cells, 0);
  cell_count_.assign(cells, 0);
  component_.resize(fleet_size_);
  stayed_.resize(fleet_size_);
  sort_keys_.resize(std::max(fleet_size_, config_.max_active));  // others or pending tasks
  obs_context_.pending.resize(config_.max_active);
  obs_context_.best_by_depot.resize(scenario_->depots().size());
  obs_context_.pending_depot_cells.resize(scenario_->depots().size());
  obs_context_.pending_depot_keys.resize(scenario_->depots().size());
  obs_context_.held_index.resize(fleet_size_);
  rank_keys_.resize(std::max(fleet_size_ + 8, 32));  // padded blocks of 8, 16 or 32
  ranks_.resize(std::max(fleet_size_ + 8, 32));
  const int64_t w = scenario_->width(), h = scenario_->height();
  rank_keys_fit_ =
      fleet_size_ <= (1 << kRankIdBits) && (w * w + h * h) < (int64_t{1} << (32 - kRankIdBits));
  reset(0);
}

int Env::observation_size(const EnvConfig& config) {
  int size = 0;
  for (const ObservationBlock& block : observation_blocks(config)) size += block.size;
  return size;
}

void Env::reset(uint64_t seed) {
  if (phase_timer_) phase_timer_->start();
  state_.rng.reseed(seed);
  state_.step = 0;
  state_.next_task_id = 0;
  state_.last = StepResult{};
  state_.metrics = EpisodeMetrics{};
  state_.metrics.seed = seed;
  const int depots = static_cast<int>(scenario_->depots().size());
  for (int i = 0; i < fleet_size_; ++i) {
    Uav& uav = state_.uavs[i];
    uav.cell = scenario_->depot_cell(i % depots);  // home: depot i mod |D|
    uav.payload = config_.payload_max;
    uav.battery_wh = config_.battery_wh;
    uav.task_id = -1;
    uav.grounded = false;
    uav.delivered = 0;
    uav.last_move = kStay;
    set_grounded_if_empty(uav);
  }
  state_.tasks.clear();
  std::fill(state_.inventory.begin(), state_.inventory.end(), config_.inventory0);
  std::fill(state_.restock_open.begin(), state_.restock_open.end(), 0);
  // At reset every UAV knows every position.
  for (int i = 0; i < fleet_size_; ++i) {
    for (int j = 0; j < fleet_size_; ++j)
      state_.known[i * fleet_size_ + j] = {state_.uavs[j].cell, 0};
  }
  task_log_.clear();
  lap(StepPhase::kReset);
}

StepResult Env::step(std::span<const int8_t> actions, std::span<float> rewards) {
  if (state_.last.done())
    throw std::logic_error("Env::step called after the episode ended; reset first");
  if (static_cast<int>(actions.size()) != fleet_size_ ||
      static_cast<int>(rewards.size()) != fleet_size_) {
    throw std::invalid_argument("Env::step: expected " + std::to_string(fleet_size_) +
                                " actions and rewards");
  }
  if (phase_timer_) phase_timer_->start();
  ++state_.step;  // 1
  std::fill(rewards_.begin(), rewards_.end(), 0.0);
  std::fill(step_rows_.begin(), step_rows_.end(), 0.0);
  const bool potential_shaping = config_.reward.shaping == Shaping::kPotential;
  count_pending_by_depot();  // the state s the step starts from
  if (potential_shaping) {
    for (int i = 0; i < fleet_size_; ++i) potential_before_[i] = potential(i);
  }
  lap(StepPhase::kPrepare);
  move_uavs(actions);  // 2
  lap(StepPhase::kMove);
  check_deadlines();  // 4, before service (the 2026-12-16 correction)
  lap(StepPhase::kDeadlines);
  const bool serviced = serve_uavs();  // 3
  lap(StepPhase::kService);
  update_inventories();  // 5
  lap(StepPhase::kInventories);
  arrive();  // 6
  lap(StepPhase::kArrivals);
  communicate();  // 7
  lap(StepPhase::kCommunication);
  count_pending_by_depot();   // 8: pending after this step's arrival
  state_.last = check_end();  // termination decides Phi(s') = 0
  if (potential_shaping) {
    add_potential_shaping(state_.last.terminated);
  } else {
    add_proximity_rewards();
  }
  lap(StepPhase::kRewards);
  state_.metrics.steps = state_.step;
  state_.metrics.mission_time_s += config_.step_s() + (serviced ? config_.service_s : 0.0);
  for (int i = 0; i < fleet_size_; ++i) {
    rewards[i] = static_cast<float>(rewards_[i]);
    state_.metrics.episode_return += rewards_[i];
  }
  finish_step_metrics();
  if (state_.last.done()) {
    state_.metrics.success = state_.last.success;
    state_.metrics.terminated = state_.last.terminated;
    state_.metrics.truncated = state_.last.truncated;
    state_.metrics.active_at_end = static_cast<int>(state_.tasks.size());
    state_.metrics.delivered_per_uav_min = state_.uavs.front().delivered;
    state_.metrics.delivered_per_uav_max = state_.uavs.front().delivered;
    for (const Uav& uav : state_.uavs) {
      state_.metrics.delivered_per_uav_min =
          std::min(state_.metrics.delivered_per_uav_min, uav.delivered);
      state_.metrics.delivered_per_uav_max =
          std::max(state_.metrics.delivered_per_uav_max, uav.delivered);
    }
  }
  lap(StepPhase::kMetrics);
  return state_.last;
}

void Env::finish_step_metrics() {
  const double* row = step_rows_.data();
  for (int i = 0; i < fleet_size_; ++i, row += kRewardRowCount) {
    for (int k = 0; k < kRewardRowCount; ++k) state_.metrics.reward_by_row[k] += row[k];
    state_.metrics.holding_steps += state_.uavs[i].task_id >= 0 ? 1 : 0;
    state_.metrics.idle_steps += stayed_[i];
  }
}

StepResult Env::check_end() {
  StepResult result;
  bool anyone_holds = false;
  bool all_grounded = true;
  for (const Uav& uav : state_.uavs) {
    anyone_holds |= uav.task_id >= 0;
    all_grounded &= uav.grounded;
  }
  if (state_.metrics.delivered >= config_.tasks_to_complete && !anyone_holds) {
    result.terminated = true;
    result.success = true;
  } else if (all_grounded) {
    result.terminated = true;
  }
  result.truncated = !result.terminated && state_.step >= config_.max_steps;
  return result;
}

}  // namespace uavmarl
