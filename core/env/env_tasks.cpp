// Step phases 4-6: deadlines (expiry, lateness, deaths), clinic inventories and their
// restock tasks, and random arrivals (core/env/RULES.md sections 3 and 4).
#include "core/env/env.h"

#include <algorithm>

namespace uavmarl {

int Env::create_task(int clinic, Urgency urgency, bool restock) {
  Task task;
  task.id = state_.next_task_id++;
  task.source_depot = scenario_->source_depot(clinic);
  task.target_clinic = clinic;
  task.urgency = urgency;
  task.created_step = state_.step;
  task.deadline_step = state_.step + config_.deadline(urgency);
  task.restock = restock;
  task.patient_alive = !restock;
  state_.tasks.push_back(task);  // capacity max_active was reserved: no allocation
  ++state_.metrics.tasks_created;
  ++state_.metrics.created_by_urgency[static_cast<int>(urgency)];
  if (restock) ++state_.metrics.restocks_created;
  if (feasible_on_time(task)) ++state_.metrics.on_time_feasible;
  if (record_tasks_) {
    task_log_.push_back(TaskRecord{task.id, task.source_depot, clinic, urgency, restock,
                                   task.created_step, task.deadline_step, -1, -1, -1});
  }
  return task.id;
}

void Env::remove_task(int index) {
  // Erase keeps creation order, which the tie-breaks by id rely on.
  state_.tasks.erase(state_.tasks.begin() + index);
}

bool Env::feasible_on_time(const Task& task) const {
  const Cell source = scenario_->depot_cell(task.source_depot);
  const int leg = manhattan(source, scenario_->clinic_cell(task.target_clinic));
  const int budget = task.deadline_step - task.created_step;
  for (const Uav& uav : state_.uavs) {
    if (uav.grounded || uav.task_id >= 0) continue;
    if (manhattan(uav.cell, source) + leg <= budget) return true;
  }
  return false;
}

void Env::penalise_violation(const Task& task, int holder) {
  const RewardConfig& r = config_.reward;
  const bool critical = task.urgency == Urgency::kCritical;
  if (critical && task.patient_alive) ++state_.metrics.deaths;
  const double mortality = critical ? r.mortality : 0.0;
  if (holder >= 0) {
    pay(holder, RewardRow::kViolation, r.deadline_violation);
    pay(holder, RewardRow::kMortality, mortality);
    return;
  }
  // Nobody is to blame for a pending task: split over the fleet.
  for (int i = 0; i < fleet_size_; ++i) {
    pay(i, RewardRow::kViolation, r.deadline_violation / fleet_size_);
    pay(i, RewardRow::kMortality, mortality / fleet_size_);
  }
}

void Env::check_deadlines() {
  for (int index = 0; index < static_cast<int>(state_.tasks.size());) {
    Task& task = state_.tasks[index];
    if (state_.step <= task.deadline_step) {
      ++index;
      continue;
    }
    if (task.holder < 0) {  // expires pending
      ++state_.metrics.expired;
      penalise_violation(task, -1);
      if (task.restock) state_.restock_open[task.target_clinic] = 0;
      remove_task(index);
      continue;
    }
    if (!task.late) {  // goes late once, stays held
      task.late = true;
      penalise_violation(task, task.holder);
      if (task.urgency == Urgency::kCritical) task.patient_alive = false;
    }
    ++index;
  }
}

void Env::update_inventories() {
  std::fill(waiting_patients_.begin(), waiting_patients_.end(), 0);
  for (const Task& task : state_.tasks) {
    if (task.patient_alive) ++waiting_patients_[task.target_clinic];
  }
  const int clinics = static_cast<int>(state_.inventory.size());
  for (int c = 0; c < clinics; ++c) {
    double& units = state_.inventory[c];
    units = std::max(0.0, units - config_.consumption * (1.0 + waiting_patients_[c] / 10.0));
    if (units >= config_.restock_threshold || state_.restock_open[c]) continue;
    // A restock counts against max_active; when full it is raised on a later step.
    if (static_cast<int>(state_.tasks.size()) >= config_.max_active) continue;
    create_task(c, units == 0.0 ? Urgency::kUrgent : Urgency::kStandard, true);
    state_.restock_open[c] = 1;
  }
}

Urgency Env::draw_urgency() {
  const double u = state_.rng.uniform();
  const auto& p = config_.urgency_probability;
  if (u < p[0]) return Urgency::kCritical;
  if (u < p[0] + p[1]) return Urgency::kUrgent;
  return Urgency::kStandard;
}

void Env::arrive() {
  if (!state_.rng.bernoulli(config_.arrival_rate)) return;
  if (static_cast<int>(state_.tasks.size()) >= config_.max_active) {
    ++state_.metrics.tasks_dropped;
    return;
  }
  const Urgency urgency = draw_urgency();
  const int clinic =
      static_cast<int>(state_.rng.below(static_cast<uint32_t>(state_.inventory.size())));
  create_task(clinic, urgency, false);
}

int Env::inject_task(int clinic, Urgency urgency, bool restock) {
  if (static_cast<int>(state_.tasks.size()) >= config_.max_active) return -1;
  if (restock) state_.restock_open[clinic] = 1;
  return create_task(clinic, urgency, restock);
}

}  // namespace uavmarl
