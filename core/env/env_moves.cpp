// Step phase 2: moves, all UAVs at once, with the energy they cost and the rewards tied
// to moving (distance reduction, progress, depot visit, movement cost, idling).
#include "core/env/env.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavmarl {
namespace {

constexpr int kDx[kActionCount] = {0, 0, 0, 1, -1};
constexpr int kDy[kActionCount] = {0, 1, -1, 0, 0};
constexpr int kOpposite[kActionCount] = {kStay, kSouth, kNorth, kWest, kEast};

}  // namespace

void Env::count_pending_by_depot() {
  std::fill(pending_by_depot_.begin(), pending_by_depot_.end(), 0);
  for (const Task& task : state_.tasks) {
    if (task.holder < 0) ++pending_by_depot_[task.source_depot];
  }
  pending_depot_count_ = 0;
  for (int d = 0; d < static_cast<int>(pending_by_depot_.size()); ++d) {
    if (pending_by_depot_[d] > 0)
      pending_depot_cells_[pending_depot_count_++] = scenario_->depot_cell(d);
  }
}

void Env::move_uavs(std::span<const int8_t> actions) {
  // Targets are those at the start of the step (pending_by_depot_, counted by step()).
  const bool table_shaping = config_.reward.shaping == Shaping::kTable;
  const RewardConfig& r = config_.reward;
  const double half_payload = config_.payload_max / 2.0;
  for (int i = 0; i < fleet_size_; ++i) {
    Uav& uav = state_.uavs[i];
    const int action = actions[i];
    if (action < 0 || action >= kActionCount) {
      throw std::invalid_argument("Env::step: action " + std::to_string(action) + " of UAV " +
                                  std::to_string(i) + " is not in [0, 4]");
    }
    const Cell next{uav.cell.x + kDx[action], uav.cell.y + kDy[action]};
    const bool on_grid =
        next.x >= 0 && next.y >= 0 && next.x < scenario_->width() && next.y < scenario_->height();
    // Grounded UAVs ignore their actions; a move off the grid counts as a stay.
    const bool moves = !uav.grounded && action != kStay && on_grid;
    stayed_[i] = !moves;
    if (!moves) {
      if (scenario_->depot_at(uav.cell) < 0) pay(i, RewardRow::kIdle, r.idle);
      uav.last_move = kStay;
      continue;
    }
    state_.metrics.undo_moves += uav.last_move == kOpposite[action] ? 1 : 0;
    uav.last_move = action;
    const Cell before = uav.cell;
    int distance_before = -1;
    int distance_after = -1;
    if (const Task* task = uav.task_id >= 0 ? find_task(uav.task_id) : nullptr) {
      const Cell target = scenario_->clinic_cell(task->target_clinic);
      distance_before = manhattan(before, target);
      distance_after = manhattan(next, target);
    } else {
      distance_before = nearest_pending_source_distance(before);
      distance_after = nearest_pending_source_distance(next);
    }
    uav.cell = next;
    uav.battery_wh -= config_.move_wh;
    state_.metrics.energy_wh += config_.move_wh;
    state_.metrics.distance_km += config_.cell_m / 1000.0;
    pay(i, RewardRow::kMoveCost, r.move_cost);
    // Branch-free: under a random policy whether a move gets closer is a coin toss, and
    // a mispredicted branch here cost more than the arithmetic. Under potential shaping
    // the two distance rows are replaced by the potential term (env_shaping.cpp).
    const int reduction =
        table_shaping && distance_before >= 0 ? std::max(0, distance_before - distance_after) : 0;
    const bool progressed = reduction > 0 && uav.task_id >= 0;
    const bool visits_depot = scenario_->depot_at(next) >= 0 && scenario_->depot_at(before) < 0 &&
                              uav.payload <= half_payload;
    pay(i, RewardRow::kDistanceReduction, r.distance_reduction * reduction);
    pay(i, RewardRow::kProgress, progressed ? r.progress : 0.0);
    pay(i, RewardRow::kDepotVisit, visits_depot ? r.depot_visit : 0.0);
    set_grounded_if_empty(uav);
  }
  // Conflicts: every cell holding two or more UAVs after the moves, once per step.
  if (++state_.stamp == 0) {  // wrapped: forget every old stamp
    std::fill(cell_stamp_.begin(), cell_stamp_.end(), 0);
    state_.stamp = 1;
  }
  for (const Uav& uav : state_.uavs) {
    const int cell = scenario_->cell_index(uav.cell);
    if (cell_stamp_[cell] != state_.stamp) {
      cell_stamp_[cell] = state_.stamp;
      cell_count_[cell] = 1;
    } else if (++cell_count_[cell] == 2) {
      ++state_.metrics.conflicts;
    }
  }
}

}  // namespace uavmarl
