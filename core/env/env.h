// The medical-delivery environment: one episode of N UAVs on the grid, stepped with the
// order of core/env/RULES.md section 4 (core/env/step.cpp). A pure function of (config, seed,
// actions): all randomness comes from one Rng reseeded by reset(). Every buffer is sized in the
// constructor, so reset() and step() never allocate (unless the task log is recording).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env_config.h"
#include "core/env/episode_metrics.h"
#include "core/env/phases.h"
#include "core/env/reward_rows.h"
#include "core/env/scenario.h"
#include "core/env/sim.h"
#include "core/env/step_phases.h"
#include "core/env/task.h"
#include "core/random/rng.h"

namespace uavmarl {

class Env {
 public:
  Env(const EnvConfig& config, std::shared_ptr<const Scenario> scenario);

  static int observation_size(const EnvConfig& config);
  int observation_size() const { return obs_size_; }
  int fleet_size() const { return sim_.fleet_size; }

  void reset(uint64_t seed);
  // Applies one action per UAV (Action values); writes this step's reward per UAV into
  // `rewards` (fleet_size floats). The step is step_sim (core/env/step.cpp).
  StepResult step(std::span<const int8_t> actions, std::span<float> rewards);
  // Observations of every UAV, row-major fleet_size x observation_size (section 7).
  void write_observations(std::span<float> out) const;
  void write_observation(int uav, float* out) const;

  // State, for heuristic policies, recording and tests.
  const EnvConfig& config() const { return sim_.config; }
  const Scenario& scenario() const { return *sim_.scenario; }
  int step_count() const { return sim_.state.step; }
  bool done() const { return sim_.state.last.done(); }
  const std::vector<Uav>& uavs() const { return sim_.state.uavs; }
  // Active tasks (pending or held), in creation order.
  std::span<const Task> active_tasks() const {
    return {sim_.state.tasks.data(), sim_.state.tasks.size()};
  }
  const Task* find_task(int id) const { return find_active_task(sim_, id); }
  double inventory(int clinic) const { return sim_.state.inventory[clinic]; }
  const Sighting& sighting(int observer, int other) const {
    return sim_.state.known[observer * sim_.fleet_size + other];
  }
  const EpisodeMetrics& metrics() const { return sim_.state.metrics; }
  // The last step's reward of every UAV split by row, fleet_size x kRewardRowCount,
  // row-major; a UAV's rows add up to its reward.
  std::span<const double> step_reward_rows() const { return sim_.scratch.reward_rows; }
  const Rng& rng() const { return sim_.state.rng; }

  // Checkpoints: the whole state between steps, and its restoration into an Env built
  // with the same config and scenario; stepping it then gives what the exported Env
  // would have. check_state throws std::invalid_argument naming what does not fit (a
  // size, or a cell, index or id out of range); import_state checks first, so it leaves
  // the Env unchanged when it throws.
  EnvState export_state() const;
  void check_state(const EnvState& state) const;
  void import_state(const EnvState& state);

  // Timing for `bench env`: every phase of step(), reset() and write_observations() adds
  // its wall time to TIMER (null: off, the default). The timer must outlive its use.
  void set_phase_timer(StepPhaseTimer* timer) { phase_timer_ = timer; }

  // Recording: keeps a row per task created (allocates; off by default).
  void set_record_tasks(bool on) { sim_.record_tasks = on; }
  const std::vector<TaskRecord>& task_log() const { return sim_.task_log; }

  // Test hooks: place the world in a chosen state between steps.
  Uav& mutable_uav(int i) { return sim_.state.uavs[i]; }
  void set_inventory(int clinic, double units) { sim_.state.inventory[clinic] = units; }
  // Adds a pending task now (returns its id, or -1 when max_active tasks are active).
  int inject_task(int clinic, Urgency urgency, bool restock = false);

 private:
  // Observation: what all UAVs' observations share, gathered once per call.
  struct PendingView {
    Cell source;
    Cell target;
    Urgency urgency = Urgency::kStandard;
    float remaining = 0.0f;
    uint64_t tie_key = 0;
  };
  struct ObservationContext {
    float inv_w = 0, inv_h = 0, inv_max_steps = 0, inv_standard = 0;
    float offset_x = 0, offset_y = 0;  // multipliers of dx, dy (obs.offsets)
    float active_fraction = 0, pending_fraction = 0, mission_progress = 0;
    int pending_count = 0;
    std::vector<PendingView> pending;  // capacity max_active
    // Per depot, the smallest tie key of its pending tasks (kNoPending when none): the
    // nearest pending task of a UAV is the best of these after the depots' distances, as
    // every task of a depot starts from the same cell. Sized once.
    std::vector<uint64_t> best_by_depot;
    int pending_depots = 0;                 // depots with a pending task, listed below
    std::vector<Cell> pending_depot_cells;  // sized once (depots)
    std::vector<uint64_t> pending_depot_keys;
    std::vector<int> held_index;  // per UAV, the index of its task in the active tasks, or -1
  };
  static constexpr uint64_t kNoPending = ~uint64_t{0};
  void gather_observation_context() const;
  void write_observation_in_context(int uav, float* out) const;

  Sim sim_;
  int obs_size_ = 0;
  mutable std::vector<uint64_t> sort_keys_;  // observation scratch
  mutable std::vector<uint32_t> rank_keys_;  // others: squared distance << kRankIdBits | id
  mutable std::vector<int32_t> ranks_;
  bool rank_keys_fit_ = false;  // grid and fleet small enough for 32-bit rank keys
  mutable ObservationContext obs_context_;
  StepPhaseTimer* phase_timer_ = nullptr;
  void lap(StepPhase phase) const {
    if (phase_timer_) phase_timer_->lap(phase);
  }
};

}  // namespace uavmarl
