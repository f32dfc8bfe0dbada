// The `greedy` baseline (algorithms/README.md): a central dispatcher that sees the full state.
// Each step it assigns free UAVs to pending tasks, earliest deadline first, each task to
// the nearest free UAV (one UAV per task); a UAV with a task flies to its clinic by a
// shortest path, and idle UAVs park at the nearest depot (staying there refills them).
// It is the yardstick a learned policy must beat.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {

class GreedyDispatcher {
 public:
  GreedyDispatcher(int fleet_size, int max_active);
  void plan(const Env& env, std::span<int8_t> actions);

 private:
  std::vector<int> task_order_;  // indices into env.active_tasks()
  std::vector<int> goal_depot_;  // per UAV: depot to fetch from, -1 if none
};

// One step along a shortest (Manhattan) path: the axis with the larger gap first.
int8_t step_toward(Cell from, Cell to);
// Off a depot cell to a neighbour that is not one (pickups there are automatic); else stay.
int8_t step_off_depot(const Scenario& scenario, Cell at);

}  // namespace uavmarl
