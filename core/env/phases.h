// The phases of a step (core/env/RULES.md section 4), each a function of the Sim
// (core/env/sim.h), called in order by step_sim (core/env/step.cpp). The numbers are the
// rule book's; deadlines (4) run before service (3), as section 4 says. Below them, the
// small operations several phases share.
#pragma once

#include <cstdint>
#include <span>

#include "core/env/sim.h"

namespace uavmarl {

// 1, and what the step starts from: rewards cleared, pending tasks counted, potentials.
void begin_step(Sim& sim);
// 2: moves, batteries, conflicts, and the rewards tied to moving (env_moves.cpp).
void move_uavs(Sim& sim, std::span<const int8_t> actions);
// 4: deadlines: expiry, lateness, deaths (env_tasks.cpp).
void check_deadlines(Sim& sim);
// 3: pickups, deliveries and refills; true when any UAV was serviced (env_service.cpp).
bool serve_uavs(Sim& sim);
// 5: clinic consumption and restock requests (env_tasks.cpp).
void update_inventories(Sim& sim);
// 6: random arrivals (env_tasks.cpp).
void arrive(Sim& sim);
// 7: sightings within radio range, and relays (env_comm.cpp).
void communicate(Sim& sim);
// 8: pending counted again, the end checked, distance or potential shaping paid (step.cpp,
// env_shaping.cpp).
StepResult end_step(Sim& sim);
// The step's metrics, and its rewards handed out into REWARDS (step.cpp).
void record_step(Sim& sim, bool serviced, std::span<float> rewards);

// Shared operations.
// Adds a pending task now (the id), counting it in the metrics and the task log.
int create_task(Sim& sim, int clinic, Urgency urgency, bool restock);
// Removes the active task at INDEX, keeping creation order, which the tie-breaks by id rely on.
void remove_task(Sim& sim, int index);
// Recounts pending tasks per depot (scratch.pending_by_depot and the depots that have one).
void count_pending_by_depot(Sim& sim);
// Phi_i of section 5a, from the last count of pending tasks (env_shaping.cpp).
double potential(const Sim& sim, int uav);
void add_proximity_rewards(Sim& sim);
void add_potential_shaping(Sim& sim, bool terminal);

// Inline: called for every UAV in the moves, service and rewards of every step.
inline const Task* find_active_task(const Sim& sim, int id) {
  for (const Task& task : sim.state.tasks) {
    if (task.id == id) return &task;
  }
  return nullptr;
}
inline void pay(Sim& sim, int uav, RewardRow row, double reward) {
  sim.scratch.rewards[uav] += reward;
  sim.scratch.reward_rows[static_cast<size_t>(uav) * kRewardRowCount + row_index(row)] += reward;
}
inline void set_grounded_if_empty(const Sim& sim, Uav& uav) {
  // Grounded for good once the battery cannot pay for a move. Repeated subtraction of
  // 0.8 Wh drifts by ulps, so "cannot pay" allows for that: 500 Wh pays exactly 625 moves.
  const double tolerance_wh = 1e-9 * sim.config.battery_wh;
  if (uav.battery_wh < tolerance_wh) uav.battery_wh = 0.0;
  if (uav.battery_wh < sim.config.move_wh - tolerance_wh) uav.grounded = true;
}
// Manhattan cells to the nearest depot with a pending task (as last counted by
// count_pending_by_depot), or -1 when none.
inline int nearest_pending_source_distance(const Sim& sim, Cell from) {
  int best = -1;
  for (int k = 0; k < sim.scratch.pending_depot_count; ++k) {
    const int distance = manhattan(from, sim.scratch.pending_depot_cells[k]);
    if (best < 0 || distance < best) best = distance;
  }
  return best;
}

}  // namespace uavmarl
