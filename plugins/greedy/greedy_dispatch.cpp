#include "plugins/greedy/greedy_dispatch.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace uavmarl {

int8_t step_toward(Cell from, Cell to) {
  const int dx = to.x - from.x;
  const int dy = to.y - from.y;
  if (dx == 0 && dy == 0) return kStay;
  if (std::abs(dx) >= std::abs(dy)) return dx > 0 ? kEast : kWest;
  return dy > 0 ? kNorth : kSouth;
}

int8_t step_off_depot(const Scenario& scenario, Cell at) {
  if (scenario.depot_at(at) < 0) return kStay;
  constexpr int8_t kMoves[] = {kNorth, kSouth, kEast, kWest};
  constexpr int kDx[] = {0, 0, 1, -1};
  constexpr int kDy[] = {1, -1, 0, 0};
  for (int k = 0; k < 4; ++k) {
    const Cell next{at.x + kDx[k], at.y + kDy[k]};
    const bool on_grid =
        next.x >= 0 && next.y >= 0 && next.x < scenario.width() && next.y < scenario.height();
    if (on_grid && scenario.depot_at(next) < 0) return kMoves[k];
  }
  return kStay;
}

GreedyDispatcher::GreedyDispatcher(int fleet_size, int max_active) {
  task_order_.reserve(max_active);
  goal_depot_.resize(fleet_size);
}

void GreedyDispatcher::plan(const Env& env, std::span<int8_t> actions) {
  const auto& uavs = env.uavs();
  const auto tasks = env.active_tasks();
  const Scenario& scenario = env.scenario();
  const int n = static_cast<int>(uavs.size());
  std::fill(goal_depot_.begin(), goal_depot_.end(), -1);

  task_order_.clear();
  for (int k = 0; k < static_cast<int>(tasks.size()); ++k) {
    if (tasks[k].holder < 0) task_order_.push_back(k);
  }
  std::sort(task_order_.begin(), task_order_.end(), [&](int a, int b) {
    if (tasks[a].deadline_step != tasks[b].deadline_step) {
      return tasks[a].deadline_step < tasks[b].deadline_step;
    }
    return tasks[a].id < tasks[b].id;
  });
  for (const int k : task_order_) {
    const Cell source = scenario.depot_cell(tasks[k].source_depot);
    int best = -1;
    int best_cost = std::numeric_limits<int>::max();
    for (int i = 0; i < n; ++i) {
      const Uav& uav = uavs[i];
      if (uav.grounded || uav.task_id >= 0 || goal_depot_[i] >= 0) continue;
      // An empty UAV needs one more step at the depot to refill before it picks up.
      const int cost = manhattan(uav.cell, source) + (uav.payload == 0 ? 1 : 0);
      if (cost < best_cost) {
        best = i;
        best_cost = cost;
      }
    }
    if (best < 0) break;  // every free UAV has a task to fetch
    goal_depot_[best] = tasks[k].source_depot;
  }

  // Mission-aware: once the deliveries done and under way reach the mission's target, take
  // no new task (pickups at a depot are automatic, so idle UAVs step off depots), so the
  // mission can end with nobody holding a task.
  int held = 0;
  for (const Uav& uav : uavs) held += uav.task_id >= 0;
  const bool finishing = env.metrics().delivered + held >= env.config().tasks_to_complete;
  if (finishing) std::fill(goal_depot_.begin(), goal_depot_.end(), -1);

  for (int i = 0; i < n; ++i) {
    const Uav& uav = uavs[i];
    if (uav.grounded) {
      actions[i] = kStay;
    } else if (const Task* held = uav.task_id >= 0 ? env.find_task(uav.task_id) : nullptr) {
      actions[i] = step_toward(uav.cell, scenario.clinic_cell(held->target_clinic));
    } else if (goal_depot_[i] >= 0) {
      actions[i] = step_toward(uav.cell, scenario.depot_cell(goal_depot_[i]));
    } else if (finishing) {
      actions[i] = step_off_depot(scenario, uav.cell);
    } else {
      actions[i] = step_toward(uav.cell, scenario.depot_cell(scenario.nearest_depot(uav.cell)));
    }
  }
}

}  // namespace uavmarl
