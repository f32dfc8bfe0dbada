#include "core/train/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/io/attribute.h"
#include "core/io/group.h"

namespace uavmarl {
namespace {

// The losses a learner reports; once one is NaN or infinite the weights are ruined, so
// training stops and the last checkpoint (written before the damage) is what remains.
constexpr const char* kCheckedScalars[] = {"policy_loss", "value_loss", "entropy"};

std::string non_finite_scalar(const std::vector<std::string>& names,
                              const std::vector<double>& values, int64_t iteration) {
  for (size_t i = 0; i < names.size() && i < values.size(); ++i) {
    for (const char* checked : kCheckedScalars) {
      if (names[i] == checked && !std::isfinite(values[i])) {
        return names[i] + " = " + std::to_string(values[i]) + " at iteration " +
               std::to_string(iteration);
      }
    }
  }
  return {};
}

std::vector<h5::Cell> curve_row(const TrainProgress& p, const IterationStats& stats,
                                double iteration_s) {
  std::vector<h5::Cell> row = {p.iterations,
                               p.env_steps,
                               p.agent_steps,
                               p.wall_s,
                               p.episodes,
                               p.window.return_mean(),
                               p.window.return_min(),
                               p.window.return_max(),
                               p.window.length_mean(),
                               p.window.success_rate(),
                               p.window.mission_time_s_mean(),
                               p.window.delivered_mean()};
  for (int r = 0; r < kRewardRowCount; ++r) {
    row.emplace_back(std::in_place_type<double>, p.window.reward_row_mean(r));
  }
  for (double v : stats.scalars) row.emplace_back(std::in_place_type<double>, v);
  row.emplace_back(std::in_place_type<double>,
                   static_cast<double>(stats.agent_steps) / std::max(iteration_s, 1e-9));
  return row;
}

void report(const TrainProgress& p, const TrainLoopOptions& options, double session_s,
            int64_t session_steps) {
  const int64_t counted = p.counted(options.count_steps_by);
  const double fraction = static_cast<double>(counted) / options.budget_steps;
  const double rate = session_steps / std::max(session_s, 1e-9);
  const double eta = rate > 0 ? (options.budget_steps - counted) / rate : NAN;
  char line[256];
  std::snprintf(line, sizeof line,
                "train %s: iter %lld, %lld/%lld steps (%.0f%%), %.0f steps/s, return %.1f, "
                "success %.2f, ETA %s",
                options.algorithm.c_str(), static_cast<long long>(p.iterations),
                static_cast<long long>(counted), static_cast<long long>(options.budget_steps),
                100.0 * fraction, rate, p.window.return_mean(), p.window.success_rate(),
                ProgressReporter::format_duration(eta).c_str());
  options.progress->report(line);
}

}  // namespace

void TrainProgress::save(h5::Location group) const {
  h5::write_int_attr(group, "iteration", iterations);
  h5::write_int_attr(group, "env_steps", env_steps);
  h5::write_int_attr(group, "agent_steps", agent_steps);
  h5::write_int_attr(group, "episodes", episodes);
  h5::write_double_attr(group, "wall_s", wall_s);
  window.save(h5::require_group(group, "episode_window"));
}

void TrainProgress::load(h5::Location group) {
  iterations = h5::read_int_attr(group, "iteration");
  env_steps = h5::read_int_attr(group, "env_steps");
  agent_steps = h5::read_int_attr(group, "agent_steps");
  episodes = h5::read_int_attr(group, "episodes");
  wall_s = h5::read_double_attr(group, "wall_s");
  window.load(h5::open_group(group, "episode_window"));
}

TrainLoopResult run_training(Algorithm& algorithm, TrainCurve& curve, TrainProgress& progress,
                             const TrainLoopOptions& options) {
  using Clock = std::chrono::steady_clock;
  const std::vector<std::string> scalar_names = algorithm.scalar_names();
  const auto session_start = Clock::now();
  const double wall_before_s = progress.wall_s;
  const int64_t counted_before = progress.counted(options.count_steps_by);
  while (progress.counted(options.count_steps_by) < options.budget_steps) {
    if (options.stop && options.stop->load()) return {TrainLoopEnd::kInterrupted, {}};
    const auto iteration_start = Clock::now();
    const IterationStats stats = algorithm.train_iteration();
    const auto now = Clock::now();
    const double iteration_s = std::chrono::duration<double>(now - iteration_start).count();
    const double session_s = std::chrono::duration<double>(now - session_start).count();
    ++progress.iterations;
    progress.env_steps += stats.env_steps;
    progress.agent_steps += stats.agent_steps;
    progress.episodes += static_cast<int64_t>(stats.episodes.size());
    progress.wall_s = wall_before_s + session_s;
    progress.window.add(stats.episodes);
    curve.append(curve_row(progress, stats, iteration_s));

    const std::string bad = non_finite_scalar(scalar_names, stats.scalars, progress.iterations);
    if (!bad.empty()) return {TrainLoopEnd::kNonFinite, bad};
    if (options.after_iteration) options.after_iteration(progress);
    if (options.progress) {
      report(progress, options, session_s,
             progress.counted(options.count_steps_by) - counted_before);
    }
  }
  return {TrainLoopEnd::kBudgetSpent, {}};
}

}  // namespace uavmarl
