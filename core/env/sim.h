// The simulator as plain data: everything a step reads and writes, in one struct, as
// PufferLib and EnvPool keep an environment (data plus a step function). The step itself is
// core/env/step.cpp, one function calling the phases of core/env/RULES.md section 4 in order;
// each phase is a function of this Sim (core/env/phases.h). Env (core/env/env.h) owns one
// Sim and is its public face: construction, reset, observations, checkpoints.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/env/env_config.h"
#include "core/env/episode_metrics.h"
#include "core/env/reward_rows.h"
#include "core/env/scenario.h"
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

// What a step rebuilds before reading it: scratch sized once by Env's constructor, so that
// no phase allocates.
struct StepScratch {
  std::vector<int> pending_by_depot;      // pending tasks per depot, as last counted
  std::vector<Cell> pending_depot_cells;  // the depots with a pending task, by index
  int pending_depot_count = 0;
  std::vector<double> rewards;           // this step, per UAV
  std::vector<double> reward_rows;       // this step, per UAV and reward row
  std::vector<double> potential_before;  // Phi_i at the start of this step (potential shaping)
  std::vector<int> permutation;          // the service order of this step
  std::vector<int> waiting_patients;     // per clinic
  std::vector<uint32_t> cell_stamp;      // conflict detection: state.stamp of the last visit
  std::vector<int> cell_count;
  std::vector<int> component;   // relay: union-find parents
  std::vector<uint8_t> stayed;  // this step: the UAV's effective action was stay
};

struct Sim {
  EnvConfig config;
  std::shared_ptr<const Scenario> scenario;
  int fleet_size = 0;
  double comm_range_cells_sq = 0.0;
  // What carries from step to step: export_state() and import_state() copy it whole. Its
  // tasks keep a capacity of max_active.
  EnvState state;
  StepScratch scratch;
  // Recording: a row per task created (allocates; off by default). Not simulation state.
  bool record_tasks = false;
  std::vector<TaskRecord> task_log;
};

}  // namespace uavmarl
