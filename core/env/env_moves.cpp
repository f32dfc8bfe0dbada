// Step phase 2: moves, all UAVs at once, with the energy they cost and the rewards tied
// to moving (distance reduction, progress, depot visit, movement cost, idling).
#include "core/env/phases.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavmarl {
namespace {

constexpr int kDx[kActionCount] = {0, 0, 0, 1, -1};
constexpr int kDy[kActionCount] = {0, 1, -1, 0, 0};
constexpr int kOpposite[kActionCount] = {kStay, kSouth, kNorth, kWest, kEast};

}  // namespace

void count_pending_by_depot(Sim& sim) {
  std::fill(sim.scratch.pending_by_depot.begin(), sim.scratch.pending_by_depot.end(), 0);
  for (const Task& task : sim.state.tasks) {
    if (task.holder < 0) ++sim.scratch.pending_by_depot[task.source_depot];
  }
  sim.scratch.pending_depot_count = 0;
  for (int d = 0; d < static_cast<int>(sim.scratch.pending_by_depot.size()); ++d) {
    if (sim.scratch.pending_by_depot[d] > 0)
      sim.scratch.pending_depot_cells[sim.scratch.pending_depot_count++] =
          sim.scenario->depot_cell(d);
  }
}

void move_uavs(Sim& sim, std::span<const int8_t> actions) {
  // Targets are those at the start of the step (scratch.pending_by_depot, counted by
  // begin_step).
  const bool table_shaping = sim.config.reward.shaping == Shaping::kTable;
  const RewardConfig& r = sim.config.reward;
  const double half_payload = sim.config.payload_max / 2.0;
  for (int i = 0; i < sim.fleet_size; ++i) {
    Uav& uav = sim.state.uavs[i];
    const int action = actions[i];
    if (action < 0 || action >= kActionCount) {
      throw std::invalid_argument("Env::step: action " + std::to_string(action) + " of UAV " +
                                  std::to_string(i) + " is not in [0, 4]");
    }
    const Cell next{uav.cell.x + kDx[action], uav.cell.y + kDy[action]};
    const bool on_grid = next.x >= 0 && next.y >= 0 && next.x < sim.scenario->width() &&
                         next.y < sim.scenario->height();
    // Grounded UAVs ignore their actions; a move off the grid counts as a stay.
    const bool moves = !uav.grounded && action != kStay && on_grid;
    sim.scratch.stayed[i] = !moves;
    if (!moves) {
      if (sim.scenario->depot_at(uav.cell) < 0) pay(sim, i, RewardRow::kIdle, r.idle);
      uav.last_move = kStay;
      continue;
    }
    sim.state.metrics.undo_moves += uav.last_move == kOpposite[action] ? 1 : 0;
    uav.last_move = action;
    const Cell before = uav.cell;
    int distance_before = -1;
    int distance_after = -1;
    if (const Task* task = uav.task_id >= 0 ? find_active_task(sim, uav.task_id) : nullptr) {
      const Cell target = sim.scenario->clinic_cell(task->target_clinic);
      distance_before = manhattan(before, target);
      distance_after = manhattan(next, target);
    } else {
      distance_before = nearest_pending_source_distance(sim, before);
      distance_after = nearest_pending_source_distance(sim, next);
    }
    uav.cell = next;
    uav.battery_wh -= sim.config.move_wh;
    sim.state.metrics.energy_wh += sim.config.move_wh;
    sim.state.metrics.distance_km += sim.config.cell_m / 1000.0;
    pay(sim, i, RewardRow::kMoveCost, r.move_cost);
    // Branch-free: under a random policy whether a move gets closer is a coin toss, and
    // a mispredicted branch here cost more than the arithmetic. Under potential shaping
    // the two distance rows are replaced by the potential term (env_shaping.cpp).
    const int reduction =
        table_shaping && distance_before >= 0 ? std::max(0, distance_before - distance_after) : 0;
    const bool progressed = reduction > 0 && uav.task_id >= 0;
    const bool visits_depot = sim.scenario->depot_at(next) >= 0 &&
                              sim.scenario->depot_at(before) < 0 && uav.payload <= half_payload;
    pay(sim, i, RewardRow::kDistanceReduction, r.distance_reduction * reduction);
    pay(sim, i, RewardRow::kProgress, progressed ? r.progress : 0.0);
    pay(sim, i, RewardRow::kDepotVisit, visits_depot ? r.depot_visit : 0.0);
    set_grounded_if_empty(sim, uav);
  }
  // Conflicts: every cell holding two or more UAVs after the moves, once per step.
  if (++sim.state.stamp == 0) {  // wrapped: forget every old stamp
    std::fill(sim.scratch.cell_stamp.begin(), sim.scratch.cell_stamp.end(), 0);
    sim.state.stamp = 1;
  }
  for (const Uav& uav : sim.state.uavs) {
    const int cell = sim.scenario->cell_index(uav.cell);
    if (sim.scratch.cell_stamp[cell] != sim.state.stamp) {
      sim.scratch.cell_stamp[cell] = sim.state.stamp;
      sim.scratch.cell_count[cell] = 1;
    } else if (++sim.scratch.cell_count[cell] == 2) {
      ++sim.state.metrics.conflicts;
    }
  }
}

}  // namespace uavmarl
