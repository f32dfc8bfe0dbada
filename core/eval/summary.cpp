#include "core/eval/summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/eval/episode_columns.h"

namespace uavmarl {

double student_t_975(int dof) {
  static constexpr std::array<double, 30> kTable = {
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher expansion around the normal quantile; < 1e-3 off for dof > 30.
  const double z = 1.959964;
  const double g1 = (z * z * z + z) / 4.0;
  const double g2 = (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / 96.0;
  return z + g1 / dof + g2 / (static_cast<double>(dof) * dof);
}

namespace {

constexpr double kZ975 = 1.959963984540054;  // the normal distribution's 97.5% quantile

// Wilson's score interval for a proportion P of N trials, at 95%.
void wilson_interval(double p, int n, MetricSummary& s) {
  const double z2 = kZ975 * kZ975;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = kZ975 / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  s.ci95_low = std::max(0.0, centre - half);
  s.ci95_high = std::min(1.0, centre + half);
}

}  // namespace

MetricSummary summarise(const std::string& name, const std::vector<double>& values,
                        MetricRange range) {
  MetricSummary s;
  s.name = name;
  double sum = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++s.count;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.count == 0) {
    s.mean = s.ci95_low = s.ci95_high = nan;
    return s;
  }
  s.mean = sum / s.count;
  if (range == MetricRange::kZeroOrOne) {
    wilson_interval(std::clamp(s.mean, 0.0, 1.0), s.count, s);
    return s;
  }
  if (s.count == 1) {
    s.ci95_low = s.ci95_high = nan;
    return s;
  }
  double squares = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  }
  const double half_width =
      student_t_975(s.count - 1) * std::sqrt(squares / (s.count - 1)) / std::sqrt(s.count);
  s.ci95_low = s.mean - half_width;
  s.ci95_high = s.mean + half_width;
  if (range != MetricRange::kAny) s.ci95_low = std::max(0.0, s.ci95_low);
  if (range == MetricRange::kUnitInterval) s.ci95_high = std::min(1.0, s.ci95_high);
  return s;
}

std::vector<MetricSummary> summarise_episodes(const std::vector<EpisodeMetrics>& episodes,
                                              int fleet_size) {
  std::vector<MetricSummary> summaries;
  std::vector<double> values(episodes.size());
  for (const MetricColumn& column : episode_metric_columns()) {
    for (size_t e = 0; e < episodes.size(); ++e) values[e] = column.value(episodes[e], fleet_size);
    summaries.push_back(summarise(column.name, values, metric_range(column)));
  }
  return summaries;
}

std::vector<MetricSummary> summarise_evaluation(const EvaluationResult& result, int fleet_size) {
  std::vector<MetricSummary> summaries = summarise_episodes(result.episodes, fleet_size);
  if (result.bounds.size() != result.episodes.size()) return summaries;
  std::vector<double> values(result.episodes.size());
  for (const BoundColumn& column : mission_bound_columns()) {
    for (size_t e = 0; e < values.size(); ++e) {
      values[e] = column.value(result.episodes[e], result.bounds[e]);
    }
    summaries.push_back(summarise(column.name, values, column.range));
  }
  return summaries;
}

}  // namespace uavmarl
