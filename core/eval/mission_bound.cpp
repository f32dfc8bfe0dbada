#include "core/eval/mission_bound.h"

#include <algorithm>
#include <limits>

namespace uavmarl {

MissionBoundTracker::MissionBoundTracker(const EnvConfig& config)
    : config_(config),
      earliest_(static_cast<size_t>(config.max_steps + config.grid_width + config.grid_height + 2),
                0) {}

void MissionBoundTracker::clear() {
  std::fill(earliest_.begin(), earliest_.end(), 0);
  last_id_seen_ = -1;
}

void MissionBoundTracker::begin(const Env& env) {
  clear();
  observe(env);
}

void MissionBoundTracker::add_task(int created_step, int trip_cells) {
  const size_t step = static_cast<size_t>(std::max(0, created_step + 1 + trip_cells));
  ++earliest_[std::min(step, earliest_.size() - 1)];
}

void MissionBoundTracker::observe(const Env& env) {
  // A task created in this step is active at its end (nothing removes a task in the step
  // that creates it), and the active tasks keep creation order, so the new ones are the
  // last, with ids above every id already counted: read back from the end to the first
  // seen one, which is at once on a step that created nothing.
  const Scenario& scenario = env.scenario();
  const std::span<const Task> tasks = env.active_tasks();
  size_t first_new = tasks.size();
  while (first_new > 0 && tasks[first_new - 1].id > last_id_seen_) --first_new;
  for (size_t i = first_new; i < tasks.size(); ++i) {
    const Task& task = tasks[i];
    add_task(task.created_step, manhattan(scenario.depot_cell(task.source_depot),
                                          scenario.clinic_cell(task.target_clinic)));
  }
  if (first_new < tasks.size()) last_id_seen_ = tasks.back().id;
}

MissionBound MissionBoundTracker::bound() const {
  const int k = config_.tasks_to_complete;
  int reached = 0;
  for (size_t step = 0; step < earliest_.size(); ++step) {
    reached += earliest_[step];
    if (reached >= k) {
      const double steps = static_cast<double>(step);
      return {steps, steps * config_.step_s() + config_.service_s};
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan};
}

std::span<const BoundColumn> mission_bound_columns() {
  using M = const EpisodeMetrics&;
  using B = const MissionBound&;
  static constexpr BoundColumn kColumns[] = {
      {"mission_bound_steps", MetricRange::kNonNegative, [](M, B b) { return b.steps; }},
      {"mission_bound_time_s", MetricRange::kNonNegative, [](M, B b) { return b.time_s; }},
      {"mission_over_bound", MetricRange::kNonNegative,
       [](M m, B b) {
         return m.success ? m.steps / b.steps : std::numeric_limits<double>::quiet_NaN();
       }},
  };
  return kColumns;
}

}  // namespace uavmarl
