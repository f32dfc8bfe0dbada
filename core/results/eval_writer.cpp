#include "core/results/eval_writer.h"

#include "core/eval/episode_columns.h"
#include "core/eval/mission_bound.h"
#include "core/eval/summary.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/dataset.h"
#include "core/io/group.h"
#include "core/io/row_columns.h"
#include "core/io/table_io.h"

namespace uavmarl {
namespace {

// One row of /eval/episodes: the episode and, when the evaluation computed them, its
// mission bound.
struct EpisodeRow {
  int32_t index = 0;
  const EpisodeMetrics* metrics = nullptr;
  const MissionBound* bound = nullptr;
};

// /eval/episodes: the episode's index and seed, every metric of core/eval/episode_columns.h
// (flags as bools, counts as int64, the rest as float64), then the mission bound's columns
// where there are bounds. The metrics name their meanings in core/env/RULES.md section 8.
h5::RowColumns<EpisodeRow> episode_columns(int fleet_size, bool with_bounds) {
  h5::RowColumns<EpisodeRow> columns;
  columns.add<int32_t>("episode", "index in the evaluation", &EpisodeRow::index)
      .add<std::string>("seed", "the episode's seed, all 64 bits as text",
                        [](const EpisodeRow& row) { return std::to_string(row.metrics->seed); });
  for (const MetricColumn& metric : episode_metric_columns()) {
    const auto value = [metric, fleet_size](const EpisodeRow& row) {
      return metric.value(*row.metrics, fleet_size);
    };
    switch (metric.kind) {
      case MetricKind::kFlag:
        columns.add<bool>(metric.name, "an episode metric, 1 or 0",
                          [value](const EpisodeRow& row) { return value(row) != 0.0; });
        break;
      case MetricKind::kCount:
        columns.add<int64_t>(metric.name, "an episode metric, a count", value);
        break;
      case MetricKind::kReal:
        columns.add<double>(metric.name, "an episode metric", value);
        break;
    }
  }
  if (with_bounds) {
    for (const BoundColumn& bound : mission_bound_columns()) {
      columns.add<double>(
          bound.name, "the mission's lower bound (core/eval/mission_bound.h)",
          [bound](const EpisodeRow& row) { return bound.value(*row.metrics, *row.bound); });
    }
  }
  return columns;
}

h5::Table episodes_table(const EvaluationResult& result, int fleet_size) {
  const bool with_bounds = result.bounds.size() == result.episodes.size();
  std::vector<EpisodeRow> rows(result.episodes.size());
  for (size_t e = 0; e < rows.size(); ++e) {
    rows[e] = {static_cast<int32_t>(e), &result.episodes[e],
               with_bounds ? &result.bounds[e] : nullptr};
  }
  return episode_columns(fleet_size, with_bounds).table(rows);
}

void write_summary(h5::File& file, const EvaluationResult& result, const EvalDescription& what) {
  const h5::Group summary = h5::create_group(file, "eval/summary");
  h5::write_int_attr(summary, "episodes", static_cast<int64_t>(result.episodes.size()));
  h5::write_string_attr(summary, "policy", what.policy);
  h5::write_string_attr(summary, "checkpoint", what.checkpoint);
  h5::write_int_attr(summary, "stochastic", what.stochastic ? 1 : 0);
  h5::write_double_attr(summary, "wall_s", result.wall_s);
  for (const MetricSummary& s : summarise_evaluation(result, what.fleet_size)) {
    h5::write_double_attr(summary, s.name + "_mean", s.mean);
    h5::write_double_attr(summary, s.name + "_ci95_low", s.ci95_low);
    h5::write_double_attr(summary, s.name + "_ci95_high", s.ci95_high);
    h5::write_int_attr(summary, s.name + "_count", s.count);
  }
}

// The columns a task table shares, of a recorded task (TaskRecord) or an active one (Task):
// both structs name these fields alike.
template <class AnyTask>
h5::RowColumns<AnyTask> task_columns() {
  return h5::RowColumns<AnyTask>()
      .template add<int32_t>("id", "sequential within the episode, in creation order", &AnyTask::id)
      .template add<int32_t>("source", "index of the depot it is fetched from",
                             &AnyTask::source_depot)
      .template add<int32_t>("target", "index of the clinic it is bound for",
                             &AnyTask::target_clinic)
      .template add<int8_t>("urgency", "0 critical, 1 urgent, 2 standard", &AnyTask::urgency)
      .template add<bool>("restock", "raised by a clinic, no patient", &AnyTask::restock)
      .template add<int32_t>("created", "step it was created in", &AnyTask::created_step)
      .template add<int32_t>("deadline", "step it is due by", &AnyTask::deadline_step);
}

// /eval/trajectories/<episode>/tasks: every task of the episode.
const h5::RowColumns<TaskRecord>& recorded_task_columns() {
  static const h5::RowColumns<TaskRecord> columns =
      task_columns<TaskRecord>()
          .add<int32_t>("picked_up", "step it was picked up in, -1 never",
                        &TaskRecord::picked_up_step)
          .add<int32_t>("delivered", "step it was delivered in, -1 never",
                        &TaskRecord::delivered_step)
          .add<int32_t>("holder", "UAV that picked it up, -1 never", &TaskRecord::holder);
  return columns;
}

// /eval/trajectories/<episode>/final_state/tasks: the tasks still active after the last step.
const h5::RowColumns<Task>& active_task_columns() {
  static const h5::RowColumns<Task> columns =
      task_columns<Task>()
          .add<int32_t>("holder", "UAV holding it, -1 while pending", &Task::holder)
          .add<bool>("late", "held past its deadline", &Task::late);
  return columns;
}

std::string reward_row_names() {
  std::string names;
  for (const std::string_view name : kRewardRowNames) {
    if (!names.empty()) names += ",";
    names += name;
  }
  return names;
}

void write_final_state(const h5::Group& trajectory_group, const Trajectory& trajectory) {
  const FinalState& f = trajectory.final_state;
  const h5::Group group = h5::create_group(trajectory_group, "final_state");
  const auto fleet = static_cast<hsize_t>(trajectory.fleet_size);
  h5::write_string_attr(group, "layout",
                        "the state after the last step; task_id -1 when none, holder -1 "
                        "while pending; urgency 0 critical, 1 urgent, 2 standard");
  h5::write_int_attr(group, "step", f.step);
  h5::write_int_attr(group, "terminated", f.end.terminated ? 1 : 0);
  h5::write_int_attr(group, "truncated", f.end.truncated ? 1 : 0);
  h5::write_int_attr(group, "success", f.end.success ? 1 : 0);
  h5::write_array<int16_t>(group, "positions", std::span<const int16_t>(f.positions), {fleet, 2});
  h5::write_array<int8_t>(group, "payload", std::span<const int8_t>(f.payload), {fleet});
  h5::write_array<float>(group, "battery_wh", std::span<const float>(f.battery_wh), {fleet});
  h5::write_array<int32_t>(group, "task_id", std::span<const int32_t>(f.task_id), {fleet});
  h5::write_array<uint8_t>(group, "grounded", std::span<const uint8_t>(f.grounded), {fleet});
  h5::write_array<float>(group, "inventory", std::span<const float>(f.inventory),
                         {static_cast<hsize_t>(trajectory.clinics)});
  h5::write_table(group, "tasks", active_task_columns().table(f.tasks));
}

void write_trajectory(h5::File& file, const Trajectory& trajectory) {
  const h5::Group group =
      h5::create_group(file, "eval/trajectories/" + std::to_string(trajectory.episode));
  const auto steps = static_cast<hsize_t>(trajectory.steps);
  const auto fleet = static_cast<hsize_t>(trajectory.fleet_size);
  h5::write_string_attr(group, "layout",
                        "row t: state when actions[t] was chosen, rewards[t] and "
                        "reward_rows[t] its outcome; urgency 0 critical, 1 urgent, 2 standard; "
                        "-1 means never");
  h5::write_array<int16_t>(group, "positions", std::span<const int16_t>(trajectory.positions),
                           {steps, fleet, 2});
  h5::write_array<int8_t>(group, "actions", std::span<const int8_t>(trajectory.actions),
                          {steps, fleet});
  h5::write_array<float>(group, "rewards", std::span<const float>(trajectory.rewards),
                         {steps, fleet});
  h5::write_array<int8_t>(group, "payload", std::span<const int8_t>(trajectory.payload),
                          {steps, fleet});
  h5::write_array<float>(group, "battery_wh", std::span<const float>(trajectory.battery_wh),
                         {steps, fleet});
  h5::write_array<float>(group, "inventory", std::span<const float>(trajectory.inventory),
                         {steps, static_cast<hsize_t>(trajectory.clinics)});
  h5::write_array<float>(group, "observations", std::span<const float>(trajectory.observations),
                         {steps, fleet, static_cast<hsize_t>(trajectory.observation_size)});
  h5::write_string_attr(h5::open_dataset(group, "observations"), "layout",
                        trajectory.observation_layout);
  h5::write_array<float>(group, "reward_rows", std::span<const float>(trajectory.reward_rows),
                         {steps, fleet, static_cast<hsize_t>(kRewardRowCount)});
  h5::write_string_attr(h5::open_dataset(group, "reward_rows"), "rows", reward_row_names());
  h5::write_table(group, "tasks", recorded_task_columns().table(trajectory.tasks));
  write_final_state(group, trajectory);
}

}  // namespace

void write_eval(h5::File& file, const EvaluationResult& result, const EvalDescription& what) {
  h5::write_table(file, "eval/episodes", episodes_table(result, what.fleet_size));
  write_summary(file, result, what);
  if (!result.trajectories.empty()) {
    h5::create_group(file, "eval/trajectories");
    for (const Trajectory& trajectory : result.trajectories) write_trajectory(file, trajectory);
  }
}

}  // namespace uavmarl
