#include "core/train/trainer.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>

#include "core/io/appendable_table.h"
#include "core/io/attribute.h"
#include "core/io/group.h"

namespace uavmarl {
namespace {

// RLlib smooths episode statistics over the last 100 episodes
// (metrics_num_episodes_for_smoothing), so a curve row is defined even in an iteration
// where no episode ended.
constexpr size_t kSmoothingEpisodes = 100;

struct EpisodeWindow {
  std::deque<EpisodeMetrics> episodes;
  void add(const std::vector<EpisodeMetrics>& finished) {
    for (const auto& m : finished) {
      episodes.push_back(m);
      if (episodes.size() > kSmoothingEpisodes) episodes.pop_front();
    }
  }
  template <class Fn>
  double mean(Fn value) const {
    if (episodes.empty()) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (const auto& m : episodes) sum += value(m);
    return sum / static_cast<double>(episodes.size());
  }
  double min_return() const {
    double v = std::numeric_limits<double>::quiet_NaN();
    for (const auto& m : episodes)
      v = std::isnan(v) ? m.episode_return : std::min(v, m.episode_return);
    return v;
  }
  double max_return() const {
    double v = std::numeric_limits<double>::quiet_NaN();
    for (const auto& m : episodes)
      v = std::isnan(v) ? m.episode_return : std::max(v, m.episode_return);
    return v;
  }
};

h5::Schema curve_schema(const std::vector<std::string>& scalars) {
  using h5::ColumnType;
  h5::Schema schema = {{"iteration", ColumnType::kInt64},
                       {"env_steps", ColumnType::kInt64},
                       {"agent_steps", ColumnType::kInt64},
                       {"wall_s", ColumnType::kFloat64},
                       {"episodes", ColumnType::kInt64}};
  for (const char* name : {"episode_return_mean", "episode_return_min", "episode_return_max",
                           "episode_len_mean", "success_rate", "mission_time_s_mean"}) {
    schema.push_back({name, ColumnType::kFloat64});
  }
  for (const auto& name : scalars) schema.push_back({name, ColumnType::kFloat64});
  schema.push_back({"samples_per_s", ColumnType::kFloat64});
  return schema;
}

}  // namespace

TrainLoopResult run_training(Algorithm& algorithm, h5::File& file,
                             const TrainLoopOptions& options) {
  auto curve =
      h5::AppendableTable::create(file, "train/curve", curve_schema(algorithm.scalar_names()));
  TrainLoopResult result;
  EpisodeWindow window;
  int64_t episodes_total = 0;
  const auto start = std::chrono::steady_clock::now();
  auto counted = [&] {
    return options.count_steps_by == StepCount::kEnvSteps ? result.env_steps : result.agent_steps;
  };
  while (counted() < options.budget_steps) {
    if (options.stop && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    const auto iteration_start = std::chrono::steady_clock::now();
    const IterationStats stats = algorithm.train_iteration();
    const double iteration_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - iteration_start).count();
    ++result.iterations;
    result.env_steps += stats.env_steps;
    result.agent_steps += stats.agent_steps;
    result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    episodes_total += static_cast<int64_t>(stats.episodes.size());
    window.add(stats.episodes);
    result.last_return_mean = window.mean([](const EpisodeMetrics& m) { return m.episode_return; });
    result.last_success_rate =
        window.mean([](const EpisodeMetrics& m) { return double(m.success); });

    std::vector<h5::Cell> row = {result.iterations, result.env_steps, result.agent_steps,
                                 result.wall_s, episodes_total};
    row.push_back(result.last_return_mean);
    row.push_back(window.min_return());
    row.push_back(window.max_return());
    row.push_back(window.mean([](const EpisodeMetrics& m) { return double(m.steps); }));
    row.push_back(result.last_success_rate);
    row.push_back(window.mean([](const EpisodeMetrics& m) { return m.mission_time_s; }));
    for (double v : stats.scalars) row.push_back(v);
    row.push_back(static_cast<double>(stats.agent_steps) / std::max(iteration_s, 1e-9));
    curve.append(row);

    if (options.progress) {
      const double fraction = static_cast<double>(counted()) / options.budget_steps;
      const double eta = fraction > 0 ? result.wall_s * (1 - fraction) / fraction : NAN;
      char line[256];
      std::snprintf(line, sizeof line,
                    "train %s: iter %lld, %lld/%lld steps, %.0f steps/s, return %.1f, success "
                    "%.2f, ETA %s",
                    options.algorithm.c_str(), static_cast<long long>(result.iterations),
                    static_cast<long long>(counted()), static_cast<long long>(options.budget_steps),
                    counted() / std::max(result.wall_s, 1e-9), result.last_return_mean,
                    result.last_success_rate, ProgressReporter::format_duration(eta).c_str());
      options.progress->report(line);
    }
  }
  return result;
}

void write_checkpoint(h5::File& file, const Algorithm& algorithm, const TrainLoopResult& counters) {
  const h5::Group group = h5::create_group(file, "train/checkpoint");
  algorithm.save(group);
  h5::write_int_attr(group, "iteration", counters.iterations);
  h5::write_int_attr(group, "env_steps", counters.env_steps);
  h5::write_int_attr(group, "agent_steps", counters.agent_steps);
  h5::write_double_attr(group, "wall_s", counters.wall_s);
  h5::write_int_attr(group, "complete", counters.interrupted ? 0 : 1);
}

}  // namespace uavmarl
