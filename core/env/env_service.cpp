// Step phase 3: service at depots and clinics, UAVs visited in a fresh random
// permutation so that no UAV index is favoured when two compete for the same task.
#include "core/env/env.h"

#include <algorithm>

namespace uavmarl {

bool Env::serve_uavs() {
  for (int i = 0; i < fleet_size_; ++i) permutation_[i] = i;
  for (int i = fleet_size_ - 1; i > 0; --i) {  // Fisher-Yates
    std::swap(permutation_[i], permutation_[state_.rng.below(static_cast<uint32_t>(i + 1))]);
  }
  bool serviced = false;
  for (const int i : permutation_) {
    refill(i);
    if (state_.uavs[i].task_id < 0) {
      serviced |= pick_up(i);
    } else {
      serviced |= deliver(i);
    }
  }
  return serviced;
}

void Env::refill(int i) {
  Uav& uav = state_.uavs[i];
  if (!stayed_[i] || uav.payload >= config_.payload_max) return;
  if (scenario_->depot_at(uav.cell) < 0) return;
  uav.payload = config_.payload_max;
  ++state_.metrics.refills;
  pay(i, RewardRow::kRefill, config_.reward.refill);
}

namespace {
// Service energy is drawn down to zero but never refused, so a grounded UAV that is
// already on its target still delivers (core/env/RULES.md section 2).
void pay_service(Uav& uav, double service_wh, EpisodeMetrics& metrics) {
  const double paid = std::min(uav.battery_wh, service_wh);
  uav.battery_wh -= paid;
  metrics.energy_wh += paid;
}

// Highest urgency, then earliest deadline, then lowest id.
bool picks_before(const Task& a, const Task& b) {
  if (a.urgency != b.urgency) return a.urgency < b.urgency;
  if (a.deadline_step != b.deadline_step) return a.deadline_step < b.deadline_step;
  return a.id < b.id;
}
}  // namespace

bool Env::pick_up(int i) {
  Uav& uav = state_.uavs[i];
  if (uav.payload < 1) return false;
  // Wind-down (section 6): once the quota is delivered the mission takes no new task.
  if (config_.wind_down && state_.metrics.delivered >= config_.tasks_to_complete) return false;
  const int depot = scenario_->depot_at(uav.cell);
  if (depot < 0) return false;
  Task* best = nullptr;
  for (Task& task : state_.tasks) {
    if (task.holder >= 0 || task.source_depot != depot) continue;
    if (best == nullptr || picks_before(task, *best)) best = &task;
  }
  if (best == nullptr) return false;
  best->holder = i;
  uav.task_id = best->id;
  uav.payload -= 1;
  pay_service(uav, config_.service_wh, state_.metrics);
  ++state_.metrics.pickups;
  pay(i, RewardRow::kPickup, config_.reward.pickup);
  if (best->urgency != Urgency::kStandard) {
    pay(i, RewardRow::kClaim, config_.reward.priority_claim);
  }
  if (record_tasks_) {
    task_log_[best->id].picked_up_step = state_.step;
    task_log_[best->id].holder = i;
  }
  set_grounded_if_empty(uav);
  return true;
}

bool Env::deliver(int i) {
  Uav& uav = state_.uavs[i];
  const int clinic = scenario_->clinic_at(uav.cell);
  if (clinic < 0) return false;
  const auto it = std::find_if(state_.tasks.begin(), state_.tasks.end(),
                               [&](const Task& task) { return task.id == uav.task_id; });
  if (it == state_.tasks.end() || it->target_clinic != clinic) return false;
  const Task& task = *it;
  const RewardConfig& r = config_.reward;
  const bool on_time = state_.step <= task.deadline_step;
  pay(i, RewardRow::kDelivery, r.delivery);
  if (on_time) {
    if (task.urgency == Urgency::kCritical) pay(i, RewardRow::kBonus, r.critical_bonus);
    if (task.urgency == Urgency::kUrgent) pay(i, RewardRow::kBonus, r.urgent_bonus);
    pay(i, RewardRow::kEarly,
        r.early * (task.deadline_step - state_.step) / config_.deadline(task.urgency));
    ++state_.metrics.delivered_on_time;
    ++state_.metrics.on_time_by_urgency[static_cast<int>(task.urgency)];
  } else {
    ++state_.metrics.delivered_late;
  }
  ++state_.metrics.delivered;
  ++uav.delivered;
  state_.metrics.latency_steps_sum += state_.step - task.created_step;
  state_.inventory[clinic] += task.restock ? config_.restock_units : config_.units_per_delivery;
  if (task.restock) state_.restock_open[clinic] = 0;
  if (record_tasks_) task_log_[task.id].delivered_step = state_.step;
  pay_service(uav, config_.service_wh, state_.metrics);
  uav.task_id = -1;
  remove_task(static_cast<int>(it - state_.tasks.begin()));
  set_grounded_if_empty(uav);
  return true;
}

}  // namespace uavmarl
