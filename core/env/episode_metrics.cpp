#include "core/env/episode_metrics.h"

#include <limits>

namespace uavmarl {
namespace {
double ratio(double numerator, double denominator) {
  return denominator > 0 ? numerator / denominator : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

double EpisodeMetrics::on_time_rate() const { return ratio(delivered_on_time, tasks_created); }

double EpisodeMetrics::on_time_rate(Urgency u) const {
  const int k = static_cast<int>(u);
  return ratio(on_time_by_urgency[k], created_by_urgency[k]);
}

double EpisodeMetrics::mean_latency_steps() const {
  return ratio(static_cast<double>(latency_steps_sum), delivered);
}

}  // namespace uavmarl
