// The rewards that depend on where a UAV stands relative to its target (core/env/RULES.md
// sections 5 and 5a): with reward.shaping = table the paper's task-proximity row (paid in
// phase 8; distance reduction and progress are paid with the moves), with
// reward.shaping = potential the term gamma Phi_i(s') - Phi_i(s) in place of all three.
// A potential-based term leaves the optimal policy unchanged (Ng, Harada and Russell
// 1999) and cannot be farmed: a closed cycle of moves earns nothing when gamma = 1.
#include <algorithm>

#include "core/env/env.h"

namespace uavmarl {

void Env::add_proximity_rewards() {
  const RewardConfig& r = config_.reward;
  for (int i = 0; i < fleet_size_; ++i) {
    if (state_.uavs[i].task_id >= 0) continue;
    const int d = nearest_pending_source_distance(state_.uavs[i].cell);
    if (d < 0) continue;
    const double closeness = 1.0 - static_cast<double>(d) / r.proximity_cells;
    if (closeness > 0) pay(i, RewardRow::kProximity, r.proximity * closeness);
  }
}

// Phi_i = -(w_reduction + w_progress [holds]) d_i + w_proximity [holds none]
// max(0, 1 - d_i / proximity_cells), d_i the distance of "distance reduction": to the held
// task's clinic, else to the nearest pending source (Phi_i = 0 when there is none).
double Env::potential(int i) const {
  const Uav& uav = state_.uavs[i];
  const RewardConfig& r = config_.reward;
  if (const Task* task = uav.task_id >= 0 ? find_task(uav.task_id) : nullptr) {
    const int d = manhattan(uav.cell, scenario_->clinic_cell(task->target_clinic));
    return -(r.distance_reduction + r.progress) * d;
  }
  const int d = nearest_pending_source_distance(uav.cell);
  if (d < 0) return 0.0;
  const double closeness = std::max(0.0, 1.0 - static_cast<double>(d) / r.proximity_cells);
  return -r.distance_reduction * d + r.proximity * closeness;
}

void Env::add_potential_shaping(bool terminal) {
  const double gamma = config_.reward.shaping_gamma;
  for (int i = 0; i < fleet_size_; ++i) {
    const double after = terminal ? 0.0 : potential(i);  // Phi = 0 in a terminal state
    pay(i, RewardRow::kShaping, gamma * after - potential_before_[i]);
  }
}

}  // namespace uavmarl
