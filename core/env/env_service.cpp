// Step phase 3: service at depots and clinics, UAVs visited in a fresh random
// permutation so that no UAV index is favoured when two compete for the same task.
#include "core/env/phases.h"

#include <algorithm>

namespace uavmarl {
namespace {

void refill(Sim& sim, int i) {
  Uav& uav = sim.state.uavs[i];
  if (!sim.scratch.stayed[i] || uav.payload >= sim.config.payload_max) return;
  if (sim.scenario->depot_at(uav.cell) < 0) return;
  uav.payload = sim.config.payload_max;
  ++sim.state.metrics.refills;
  pay(sim, i, RewardRow::kRefill, sim.config.reward.refill);
}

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

bool pick_up(Sim& sim, int i) {
  Uav& uav = sim.state.uavs[i];
  if (uav.payload < 1) return false;
  // Wind-down (section 6): once the quota is delivered the mission takes no new task.
  if (sim.config.wind_down && sim.state.metrics.delivered >= sim.config.tasks_to_complete)
    return false;
  const int depot = sim.scenario->depot_at(uav.cell);
  if (depot < 0) return false;
  Task* best = nullptr;
  for (Task& task : sim.state.tasks) {
    if (task.holder >= 0 || task.source_depot != depot) continue;
    if (best == nullptr || picks_before(task, *best)) best = &task;
  }
  if (best == nullptr) return false;
  best->holder = i;
  uav.task_id = best->id;
  uav.payload -= 1;
  pay_service(uav, sim.config.service_wh, sim.state.metrics);
  ++sim.state.metrics.pickups;
  pay(sim, i, RewardRow::kPickup, sim.config.reward.pickup);
  if (best->urgency != Urgency::kStandard) {
    pay(sim, i, RewardRow::kClaim, sim.config.reward.priority_claim);
  }
  if (sim.record_tasks) {
    sim.task_log[best->id].picked_up_step = sim.state.step;
    sim.task_log[best->id].holder = i;
  }
  set_grounded_if_empty(sim, uav);
  return true;
}

bool deliver(Sim& sim, int i) {
  Uav& uav = sim.state.uavs[i];
  const int clinic = sim.scenario->clinic_at(uav.cell);
  if (clinic < 0) return false;
  const auto it = std::find_if(sim.state.tasks.begin(), sim.state.tasks.end(),
                               [&](const Task& task) { return task.id == uav.task_id; });
  if (it == sim.state.tasks.end() || it->target_clinic != clinic) return false;
  const Task& task = *it;
  const RewardConfig& r = sim.config.reward;
  const bool on_time = sim.state.step <= task.deadline_step;
  pay(sim, i, RewardRow::kDelivery, r.delivery);
  if (on_time) {
    if (task.urgency == Urgency::kCritical) pay(sim, i, RewardRow::kBonus, r.critical_bonus);
    if (task.urgency == Urgency::kUrgent) pay(sim, i, RewardRow::kBonus, r.urgent_bonus);
    pay(sim, i, RewardRow::kEarly,
        r.early * (task.deadline_step - sim.state.step) / sim.config.deadline(task.urgency));
    ++sim.state.metrics.delivered_on_time;
    ++sim.state.metrics.on_time_by_urgency[static_cast<int>(task.urgency)];
  } else {
    ++sim.state.metrics.delivered_late;
  }
  ++sim.state.metrics.delivered;
  ++uav.delivered;
  sim.state.metrics.latency_steps_sum += sim.state.step - task.created_step;
  sim.state.inventory[clinic] +=
      task.restock ? sim.config.restock_units : sim.config.units_per_delivery;
  if (task.restock) sim.state.restock_open[clinic] = 0;
  if (sim.record_tasks) sim.task_log[task.id].delivered_step = sim.state.step;
  pay_service(uav, sim.config.service_wh, sim.state.metrics);
  uav.task_id = -1;
  remove_task(sim, static_cast<int>(it - sim.state.tasks.begin()));
  set_grounded_if_empty(sim, uav);
  return true;
}

}  // namespace

bool serve_uavs(Sim& sim) {
  for (int i = 0; i < sim.fleet_size; ++i) sim.scratch.permutation[i] = i;
  for (int i = sim.fleet_size - 1; i > 0; --i) {  // Fisher-Yates
    std::swap(sim.scratch.permutation[i],
              sim.scratch.permutation[sim.state.rng.below(static_cast<uint32_t>(i + 1))]);
  }
  bool serviced = false;
  for (const int i : sim.scratch.permutation) {
    refill(sim, i);
    if (sim.state.uavs[i].task_id < 0) {
      serviced |= pick_up(sim, i);
    } else {
      serviced |= deliver(sim, i);
    }
  }
  return serviced;
}

}  // namespace uavmarl
