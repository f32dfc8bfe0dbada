// Mean and 95% confidence interval of each episode metric (results/README.md, /eval/summary).
// The interval is Student's t on the episodes' sample standard deviation; episodes where
// a rate is undefined (NaN: no task of that class) are left out of that metric.
#pragma once

#include <string>
#include <vector>

#include "core/env/episode_metrics.h"

namespace uavmarl {

struct MetricSummary {
  std::string name;
  int count = 0;  // episodes with a defined value
  double mean = 0.0;
  double ci95_low = 0.0;
  double ci95_high = 0.0;
};

MetricSummary summarise(const std::string& name, const std::vector<double>& values);
std::vector<MetricSummary> summarise_episodes(const std::vector<EpisodeMetrics>& episodes,
                                              int fleet_size);
// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom.
double student_t_975(int dof);

}  // namespace uavmarl
