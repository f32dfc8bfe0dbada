// Step phases 4-6: deadlines (expiry, lateness, deaths), clinic inventories and their
// restock tasks, and random arrivals (core/env/RULES.md sections 3 and 4).
#include "core/env/phases.h"

#include <algorithm>

namespace uavmarl {
namespace {

bool feasible_on_time(const Sim& sim, const Task& task) {
  const Cell source = sim.scenario->depot_cell(task.source_depot);
  const int leg = manhattan(source, sim.scenario->clinic_cell(task.target_clinic));
  const int budget = task.deadline_step - task.created_step;
  for (const Uav& uav : sim.state.uavs) {
    if (uav.grounded || uav.task_id >= 0) continue;
    if (manhattan(uav.cell, source) + leg <= budget) return true;
  }
  return false;
}

void penalise_violation(Sim& sim, const Task& task, int holder) {
  const RewardConfig& r = sim.config.reward;
  const bool critical = task.urgency == Urgency::kCritical;
  if (critical && task.patient_alive) ++sim.state.metrics.deaths;
  const double mortality = critical ? r.mortality : 0.0;
  if (holder >= 0) {
    pay(sim, holder, RewardRow::kViolation, r.deadline_violation);
    pay(sim, holder, RewardRow::kMortality, mortality);
    return;
  }
  // Nobody is to blame for a pending task: split over the fleet.
  for (int i = 0; i < sim.fleet_size; ++i) {
    pay(sim, i, RewardRow::kViolation, r.deadline_violation / sim.fleet_size);
    pay(sim, i, RewardRow::kMortality, mortality / sim.fleet_size);
  }
}

Urgency draw_urgency(Sim& sim) {
  const double u = sim.state.rng.uniform();
  const auto& p = sim.config.urgency_probability;
  if (u < p[0]) return Urgency::kCritical;
  if (u < p[0] + p[1]) return Urgency::kUrgent;
  return Urgency::kStandard;
}

}  // namespace

int create_task(Sim& sim, int clinic, Urgency urgency, bool restock) {
  Task task;
  task.id = sim.state.next_task_id++;
  task.source_depot = sim.scenario->source_depot(clinic);
  task.target_clinic = clinic;
  task.urgency = urgency;
  task.created_step = sim.state.step;
  task.deadline_step = sim.state.step + sim.config.deadline(urgency);
  task.restock = restock;
  task.patient_alive = !restock;
  sim.state.tasks.push_back(task);  // capacity max_active was reserved: no allocation
  ++sim.state.metrics.tasks_created;
  ++sim.state.metrics.created_by_urgency[static_cast<int>(urgency)];
  if (restock) ++sim.state.metrics.restocks_created;
  if (feasible_on_time(sim, task)) ++sim.state.metrics.on_time_feasible;
  if (sim.record_tasks) {
    sim.task_log.push_back(TaskRecord{task.id, task.source_depot, clinic, urgency, restock,
                                      task.created_step, task.deadline_step, -1, -1, -1});
  }
  return task.id;
}

void remove_task(Sim& sim, int index) {
  // Erase keeps creation order, which the tie-breaks by id rely on.
  sim.state.tasks.erase(sim.state.tasks.begin() + index);
}

void check_deadlines(Sim& sim) {
  for (int index = 0; index < static_cast<int>(sim.state.tasks.size());) {
    Task& task = sim.state.tasks[index];
    if (sim.state.step <= task.deadline_step) {
      ++index;
      continue;
    }
    if (task.holder < 0) {  // expires pending
      ++sim.state.metrics.expired;
      penalise_violation(sim, task, -1);
      if (task.restock) sim.state.restock_open[task.target_clinic] = 0;
      remove_task(sim, index);
      continue;
    }
    if (!task.late) {  // goes late once, stays held
      task.late = true;
      penalise_violation(sim, task, task.holder);
      if (task.urgency == Urgency::kCritical) task.patient_alive = false;
    }
    ++index;
  }
}

void update_inventories(Sim& sim) {
  std::fill(sim.scratch.waiting_patients.begin(), sim.scratch.waiting_patients.end(), 0);
  for (const Task& task : sim.state.tasks) {
    if (task.patient_alive) ++sim.scratch.waiting_patients[task.target_clinic];
  }
  const int clinics = static_cast<int>(sim.state.inventory.size());
  for (int c = 0; c < clinics; ++c) {
    double& units = sim.state.inventory[c];
    units = std::max(
        0.0, units - sim.config.consumption * (1.0 + sim.scratch.waiting_patients[c] / 10.0));
    if (units >= sim.config.restock_threshold || sim.state.restock_open[c]) continue;
    // A restock counts against max_active; when full it is raised on a later step.
    if (static_cast<int>(sim.state.tasks.size()) >= sim.config.max_active) continue;
    create_task(sim, c, units == 0.0 ? Urgency::kUrgent : Urgency::kStandard, true);
    sim.state.restock_open[c] = 1;
  }
}

void arrive(Sim& sim) {
  if (!sim.state.rng.bernoulli(sim.config.arrival_rate)) return;
  if (static_cast<int>(sim.state.tasks.size()) >= sim.config.max_active) {
    ++sim.state.metrics.tasks_dropped;
    return;
  }
  const Urgency urgency = draw_urgency(sim);
  const int clinic =
      static_cast<int>(sim.state.rng.below(static_cast<uint32_t>(sim.state.inventory.size())));
  create_task(sim, clinic, urgency, false);
}

}  // namespace uavmarl
