// The rewards that depend on where a UAV stands relative to its target (core/env/RULES.md
// sections 5 and 5a): with reward.shaping = table the paper's task-proximity row (paid in
// phase 8; distance reduction and progress are paid with the moves), with
// reward.shaping = potential the term gamma Phi_i(s') - Phi_i(s) in place of all three.
// A potential-based term leaves the optimal policy unchanged (Ng, Harada and Russell
// 1999) and cannot be farmed: a closed cycle of moves earns nothing when gamma = 1.
#include <algorithm>

#include "core/env/phases.h"

namespace uavmarl {

void add_proximity_rewards(Sim& sim) {
  const RewardConfig& r = sim.config.reward;
  for (int i = 0; i < sim.fleet_size; ++i) {
    if (sim.state.uavs[i].task_id >= 0) continue;
    const int d = nearest_pending_source_distance(sim, sim.state.uavs[i].cell);
    if (d < 0) continue;
    const double closeness = 1.0 - static_cast<double>(d) / r.proximity_cells;
    if (closeness > 0) pay(sim, i, RewardRow::kProximity, r.proximity * closeness);
  }
}

// Phi_i = -(w_reduction + w_progress [holds]) d_i + w_proximity [holds none]
// max(0, 1 - d_i / proximity_cells), d_i the distance of "distance reduction": to the held
// task's clinic, else to the nearest pending source (Phi_i = 0 when there is none).
double potential(const Sim& sim, int i) {
  const Uav& uav = sim.state.uavs[i];
  const RewardConfig& r = sim.config.reward;
  if (const Task* task = uav.task_id >= 0 ? find_active_task(sim, uav.task_id) : nullptr) {
    const int d = manhattan(uav.cell, sim.scenario->clinic_cell(task->target_clinic));
    return -(r.distance_reduction + r.progress) * d;
  }
  const int d = nearest_pending_source_distance(sim, uav.cell);
  if (d < 0) return 0.0;
  const double closeness = std::max(0.0, 1.0 - static_cast<double>(d) / r.proximity_cells);
  return -r.distance_reduction * d + r.proximity * closeness;
}

void add_potential_shaping(Sim& sim, bool terminal) {
  const double gamma = sim.config.reward.shaping_gamma;
  for (int i = 0; i < sim.fleet_size; ++i) {
    const double after = terminal ? 0.0 : potential(sim, i);  // Phi = 0 in a terminal state
    pay(sim, i, RewardRow::kShaping, gamma * after - sim.scratch.potential_before[i]);
  }
}

}  // namespace uavmarl
