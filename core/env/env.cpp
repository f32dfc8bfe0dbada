// Construction and reset (core/env/RULES.md sections 2 and 6), and the checks around a step.
// The step is step_sim (step.cpp); its phases live in env_moves.cpp, env_service.cpp,
// env_tasks.cpp, env_comm.cpp and env_shaping.cpp; the observation in observation.cpp.
#include "core/env/env.h"

#include "core/env/observation_layout.h"
#include "core/env/step.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavmarl {

Env::Env(const EnvConfig& config, std::shared_ptr<const Scenario> scenario) {
  sim_.config = config;
  sim_.scenario = std::move(scenario);
  sim_.fleet_size = config.fleet_size;
  obs_size_ = observation_size(config);
  const double range_cells = sim_.config.comm_range_m / sim_.config.cell_m;
  sim_.comm_range_cells_sq = range_cells * range_cells;
  const auto clinics = sim_.scenario->clinics().size();
  const auto cells = static_cast<size_t>(sim_.scenario->width()) * sim_.scenario->height();
  sim_.state.uavs.resize(sim_.fleet_size);
  sim_.state.tasks.reserve(sim_.config.max_active);
  sim_.state.inventory.resize(clinics);
  sim_.state.restock_open.resize(clinics);
  sim_.scratch.waiting_patients.resize(clinics);
  sim_.scratch.pending_by_depot.resize(sim_.scenario->depots().size());
  sim_.scratch.pending_depot_cells.resize(sim_.scenario->depots().size());
  sim_.state.known.resize(static_cast<size_t>(sim_.fleet_size) * sim_.fleet_size);
  sim_.scratch.rewards.resize(sim_.fleet_size);
  sim_.scratch.reward_rows.resize(static_cast<size_t>(sim_.fleet_size) * kRewardRowCount);
  sim_.scratch.potential_before.resize(sim_.fleet_size);
  sim_.scratch.permutation.resize(sim_.fleet_size);
  sim_.scratch.cell_stamp.assign(cells, 0);
  sim_.scratch.cell_count.assign(cells, 0);
  sim_.scratch.component.resize(sim_.fleet_size);
  sim_.scratch.stayed.resize(sim_.fleet_size);
  sort_keys_.resize(std::max(sim_.fleet_size, sim_.config.max_active));  // others or pending tasks
  obs_context_.pending.resize(sim_.config.max_active);
  obs_context_.best_by_depot.resize(sim_.scenario->depots().size());
  obs_context_.pending_depot_cells.resize(sim_.scenario->depots().size());
  obs_context_.pending_depot_keys.resize(sim_.scenario->depots().size());
  obs_context_.held_index.resize(sim_.fleet_size);
  rank_keys_.resize(std::max(sim_.fleet_size + 8, 32));  // padded blocks of 8, 16 or 32
  ranks_.resize(std::max(sim_.fleet_size + 8, 32));
  const int64_t w = sim_.scenario->width(), h = sim_.scenario->height();
  rank_keys_fit_ =
      sim_.fleet_size <= (1 << kRankIdBits) && (w * w + h * h) < (int64_t{1} << (32 - kRankIdBits));
  reset(0);
}

int Env::observation_size(const EnvConfig& config) {
  int size = 0;
  for (const ObservationBlock& block : observation_blocks(config)) size += block.size;
  return size;
}

void Env::reset(uint64_t seed) {
  if (phase_timer_) phase_timer_->start();
  sim_.state.rng.reseed(seed);
  sim_.state.step = 0;
  sim_.state.next_task_id = 0;
  sim_.state.last = StepResult{};
  sim_.state.metrics = EpisodeMetrics{};
  sim_.state.metrics.seed = seed;
  const int depots = static_cast<int>(sim_.scenario->depots().size());
  for (int i = 0; i < sim_.fleet_size; ++i) {
    Uav& uav = sim_.state.uavs[i];
    uav.cell = sim_.scenario->depot_cell(i % depots);  // home: depot i mod |D|
    uav.payload = sim_.config.payload_max;
    uav.battery_wh = sim_.config.battery_wh;
    uav.task_id = -1;
    uav.grounded = false;
    uav.delivered = 0;
    uav.last_move = kStay;
    set_grounded_if_empty(sim_, uav);
  }
  sim_.state.tasks.clear();
  std::fill(sim_.state.inventory.begin(), sim_.state.inventory.end(), sim_.config.inventory0);
  std::fill(sim_.state.restock_open.begin(), sim_.state.restock_open.end(), 0);
  // At reset every UAV knows every position.
  for (int i = 0; i < sim_.fleet_size; ++i) {
    for (int j = 0; j < sim_.fleet_size; ++j)
      sim_.state.known[i * sim_.fleet_size + j] = {sim_.state.uavs[j].cell, 0};
  }
  sim_.task_log.clear();
  lap(StepPhase::kReset);
}

StepResult Env::step(std::span<const int8_t> actions, std::span<float> rewards) {
  if (sim_.state.last.done())
    throw std::logic_error("Env::step called after the episode ended; reset first");
  if (static_cast<int>(actions.size()) != sim_.fleet_size ||
      static_cast<int>(rewards.size()) != sim_.fleet_size) {
    throw std::invalid_argument("Env::step: expected " + std::to_string(sim_.fleet_size) +
                                " actions and rewards");
  }
  return step_sim(sim_, actions, rewards, phase_timer_);
}

int Env::inject_task(int clinic, Urgency urgency, bool restock) {
  if (static_cast<int>(sim_.state.tasks.size()) >= sim_.config.max_active) return -1;
  if (restock) sim_.state.restock_open[clinic] = 1;
  return create_task(sim_, clinic, urgency, restock);
}

}  // namespace uavmarl
