// The medical-delivery environment: one episode of N UAVs on the grid, stepped with the
// order of core/env/RULES.md section 4. A pure function of (config, seed, actions): all
// randomness comes from one Rng reseeded by reset(). Every buffer is sized in the
// constructor, so reset() and step() never allocate (unless the task log is recording).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env_config.h"
#include "core/env/episode_metrics.h"
#include "core/env/reward_rows.h"
#include "core/env/scenario.h"
#include "core/env/step_phases.h"
#include "core/env/task.h"
#include "core/random/rng.h"

namespace uavmarl {

enum Action : int8_t { kStay = 0, kNorth = 1, kSouth = 2, kEast = 3, kWest = 4 };
inline constexpr int kActionCount = 5;
inline constexpr int kRankIdBits = 8;
inline constexpr uint32_t kRankIdMask = (1u << kRankIdBits) - 1;

struct Uav {
  Cell cell;
  int payload = 0;
  double battery_wh = 0.0;
  int task_id = -1;  // held task, -1 when none
  bool grounded = false;
  int delivered = 0;  // deliveries this episode
  int last_move = 0;  // the effective action of the previous step (kStay when it stayed)
};

// What one UAV knows of another: last-known cell and the step it was seen.
struct Sighting {
  Cell cell;
  int step = 0;
};

struct StepResult {
  bool terminated = false;
  bool truncated = false;
  bool success = false;
  bool done() const { return terminated || truncated; }
};

// The field lists of the state's parts: visit(name, field) for every field, in a fixed
// order (S is the struct or const struct). The checkpoint codec
// (core/checkpoint/vec_env_state.cpp) is driven by them, as by for_each_metric_field, so a
// field listed here is saved and restored with no other list to keep in step; a
// static_assert on each struct's size there catches a field added but not listed.
template <typename S, typename Visit>
void for_each_uav_field(S& u, Visit&& visit) {
  visit("x", u.cell.x);
  visit("y", u.cell.y);
  visit("payload", u.payload);
  visit("battery_wh", u.battery_wh);
  visit("task_id", u.task_id);
  visit("grounded", u.grounded);
  visit("delivered", u.delivered);
  visit("last_move", u.last_move);
}
template <typename S, typename Visit>
void for_each_sighting_field(S& seen, Visit&& visit) {
  visit("x", seen.cell.x);
  visit("y", seen.cell.y);
  visit("step", seen.step);
}
template <typename S, typename Visit>
void for_each_step_result_field(S& last, Visit&& visit) {
  visit("terminated", last.terminated);
  visit("truncated", last.truncated);
  visit("success", last.success);
}

// Everything of an Env that carries from one step to the next. Env keeps it in this one
// struct, so export_state() and import_state() copy it whole, and checkpoints
// (core/checkpoint/vec_env_state.h) write it field by field. Not here, because each step rebuilds
// it before reading it: the per-step rewards, the service permutation, waiting patients, pending
// tasks per depot, the stayed flags, the relay's union-find parents, and the observation scratch.
// The conflict stamps are represented by `stamp` alone: a step only asks whether a cell's stamp
// equals the new, larger one, which no older stamp does, so importing zeroes the cell stamps and
// counts (an Env that lived past the saved step would otherwise hold stamps the coming steps
// reuse). The task log (recording) is not simulation state.
struct EnvState {
  Rng rng;
  int step = 0;  // t
  int next_task_id = 0;
  uint32_t stamp = 0;  // conflict detection: grows every step, across episodes
  StepResult last;
  EpisodeMetrics metrics;
  std::vector<Uav> uavs;              // fleet_size
  std::vector<Task> tasks;            // active, creation order, at most max_active
  std::vector<double> inventory;      // per clinic, units
  std::vector<uint8_t> restock_open;  // per clinic
  std::vector<Sighting> known;        // fleet_size x fleet_size
};

// EnvState's scalar counters, listed like the structs above.
template <typename S, typename Visit>
void for_each_counter_field(S& state, Visit&& visit) {
  visit("step", state.step);
  visit("next_task_id", state.next_task_id);
  visit("stamp", state.stamp);
}

class Env {
 public:
  Env(const EnvConfig& config, std::shared_ptr<const Scenario> scenario);

  static int observation_size(const EnvConfig& config);
  int observation_size() const { return obs_size_; }
  int fleet_size() const { return fleet_size_; }

  void reset(uint64_t seed);
  // Applies one action per UAV (Action values); writes this step's reward per UAV into
  // `rewards` (fleet_size floats).
  StepResult step(std::span<const int8_t> actions, std::span<float> rewards);
  // Observations of every UAV, row-major fleet_size x observation_size (section 7).
  void write_observations(std::span<float> out) const;
  void write_observation(int uav, float* out) const;

  // State, for heuristic policies, recording and tests.
  const EnvConfig& config() const { return config_; }
  const Scenario& scenario() const { return *scenario_; }
  int step_count() const { return state_.step; }
  bool done() const { return state_.last.done(); }
  const std::vector<Uav>& uavs() const { return state_.uavs; }
  // Active tasks (pending or held), in creation order.
  std::span<const Task> active_tasks() const { return {state_.tasks.data(), state_.tasks.size()}; }
  const Task* find_task(int id) const {
    for (const Task& task : state_.tasks) {
      if (task.id == id) return &task;
    }
    return nullptr;
  }
  double inventory(int clinic) const { return state_.inventory[clinic]; }
  const Sighting& sighting(int observer, int other) const {
    return state_.known[observer * fleet_size_ + other];
  }
  const EpisodeMetrics& metrics() const { return state_.metrics; }
  // The last step's reward of every UAV split by row, fleet_size x kRewardRowCount,
  // row-major; a UAV's rows add up to its reward.
  std::span<const double> step_reward_rows() const { return step_rows_; }
  const Rng& rng() const { return state_.rng; }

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
  void set_record_tasks(bool on) { record_tasks_ = on; }
  const std::vector<TaskRecord>& task_log() const { return task_log_; }

  // Test hooks: place the world in a chosen state between steps.
  Uav& mutable_uav(int i) { return state_.uavs[i]; }
  void set_inventory(int clinic, double units) { state_.inventory[clinic] = units; }
  // Adds a pending task now (returns its id, or -1 when max_active tasks are active).
  int inject_task(int clinic, Urgency urgency, bool restock = false);

 private:
  // Step phases, in order (section 4).
  void move_uavs(std::span<const int8_t> actions);
  bool serve_uavs();
  void refill(int i);
  bool pick_up(int i);
  bool deliver(int i);
  void check_deadlines();
  void update_inventories();
  void arrive();
  void communicate();
  void relay_knowledge();
  void add_proximity_rewards();
  StepResult check_end();

  // Helpers.
  void pay(int uav, RewardRow row, double reward) {
    rewards_[uav] += reward;
    step_rows_[static_cast<size_t>(uav) * kRewardRowCount + row_index(row)] += reward;
  }
  double potential(int uav) const;  // Phi_i of section 5a, from pending_by_depot_
  void add_potential_shaping(bool terminal);
  void finish_step_metrics();
  int create_task(int clinic, Urgency urgency, bool restock);
  void remove_task(int index);
  void penalise_violation(const Task& task, int holder);
  // Inline: called for every UAV in the moves, service and rewards of every step.
  void set_grounded_if_empty(Uav& uav) const {
    // Grounded for good once the battery cannot pay for a move. Repeated subtraction of
    // 0.8 Wh drifts by ulps, so "cannot pay" allows for that: 500 Wh pays exactly 625 moves.
    const double tolerance_wh = 1e-9 * config_.battery_wh;
    if (uav.battery_wh < tolerance_wh) uav.battery_wh = 0.0;
    if (uav.battery_wh < config_.move_wh - tolerance_wh) uav.grounded = true;
  }
  // Manhattan cells to the nearest depot with a pending task (as last counted by
  // count_pending_by_depot), or -1 when none.
  int nearest_pending_source_distance(Cell from) const {
    int best = -1;
    for (int k = 0; k < pending_depot_count_; ++k) {
      const int distance = manhattan(from, pending_depot_cells_[k]);
      if (best < 0 || distance < best) best = distance;
    }
    return best;
  }
  void count_pending_by_depot();
  bool feasible_on_time(const Task& task) const;
  Urgency draw_urgency();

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
    std::vector<int> held_index;  // per UAV, the index of its task in state_.tasks, or -1
  };
  static constexpr uint64_t kNoPending = ~uint64_t{0};
  void gather_observation_context() const;
  void write_observation_in_context(int uav, float* out) const;

  EnvConfig config_;
  std::shared_ptr<const Scenario> scenario_;
  int fleet_size_ = 0;
  int obs_size_ = 0;
  double comm_range_cells_sq_ = 0.0;

  // What carries from step to step, in one struct: export_state() and import_state()
  // copy it whole. Its tasks keep a capacity of max_active.
  EnvState state_;
  std::vector<int> pending_by_depot_;
  std::vector<Cell> pending_depot_cells_;  // the depots with a pending task, by index
  int pending_depot_count_ = 0;
  std::vector<double> rewards_;           // this step, per UAV
  std::vector<double> step_rows_;         // this step, per UAV and reward row
  std::vector<double> potential_before_;  // Phi_i at the start of this step (potential shaping)
  std::vector<int> permutation_;
  std::vector<int> waiting_patients_;
  std::vector<uint32_t> cell_stamp_;  // conflict detection: state_.stamp of the last visit
  std::vector<int> cell_count_;
  std::vector<int> component_;               // relay: union-find parents
  std::vector<uint8_t> stayed_;              // this step: the UAV's effective action was stay
  mutable std::vector<uint64_t> sort_keys_;  // observation scratch
  mutable std::vector<uint32_t> rank_keys_;  // others: squared distance << kRankIdBits | id
  mutable std::vector<int32_t> ranks_;
  bool rank_keys_fit_ = false;  // grid and fleet small enough for 32-bit rank keys
  mutable ObservationContext obs_context_;
  bool record_tasks_ = false;
  std::vector<TaskRecord> task_log_;
  StepPhaseTimer* phase_timer_ = nullptr;
  void lap(StepPhase phase) const {
    if (phase_timer_) phase_timer_->lap(phase);
  }
};

}  // namespace uavmarl
