// Mean and 95% confidence interval of each episode metric (results/README.md, /eval/summary),
// an interval that never leaves the metric's range (core/eval/episode_columns.h):
//   - 0 or 1 per episode (success, terminated, truncated): Wilson's score interval of the
//     binomial proportion. It stays inside [0, 1], keeps a width when no episode or every
//     episode succeeds (200 successes of 200: [0.981, 1]), and is defined for one episode.
//   - a fraction in [0, 1] per episode (the on-time rates): Student's t on the episodes'
//     sample standard deviation, clipped to [0, 1]. (Wilson's interval on the mean would
//     also be valid, since a [0, 1] value of mean p has a variance of at most p (1 - p),
//     but that bound is far above these rates' real spread: on the main job it was 2.5
//     to 2.9 times as wide as t's.)
//   - never negative (counts, times, distances): Student's t, its lower end clipped at 0;
//   - any other (returns, reward rows): Student's t.
// t needs two episodes: for one, its interval is NaN. Episodes where a rate is undefined
// (NaN: no task of that class) are left out of that metric.
#pragma once

#include <string>
#include <vector>

#include "core/env/episode_metrics.h"
#include "core/eval/episode_columns.h"
#include "core/eval/evaluator.h"

namespace uavmarl {

struct MetricSummary {
  std::string name;
  int count = 0;  // episodes with a defined value
  double mean = 0.0;
  double ci95_low = 0.0;
  double ci95_high = 0.0;
};

MetricSummary summarise(const std::string& name, const std::vector<double>& values,
                        MetricRange range = MetricRange::kAny);
std::vector<MetricSummary> summarise_episodes(const std::vector<EpisodeMetrics>& episodes,
                                              int fleet_size);
// The episodes' metrics and, where the evaluation has them, the mission bound's columns
// (core/eval/mission_bound.h).
std::vector<MetricSummary> summarise_evaluation(const EvaluationResult& result, int fleet_size);
// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom.
double student_t_975(int dof);

}  // namespace uavmarl
