#include "algorithms/common/batch_stats.h"

#include <cmath>
#include <limits>

namespace uavmarl {
namespace {

struct Moments {
  double mean = 0, variance = 0;
};

// Two passes in double: the spans hold up to ~10^5 float samples.
template <class F>
Moments moments(size_t n, F value) {
  Moments m;
  if (n == 0) return m;
  for (size_t i = 0; i < n; ++i) m.mean += value(i);
  m.mean /= static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) {
    const double d = value(i) - m.mean;
    m.variance += d * d;
  }
  m.variance /= static_cast<double>(n);
  return m;
}

}  // namespace

BatchStats batch_stats(std::span<const float> values, std::span<const float> targets,
                       std::span<const float> advantages) {
  const size_t n = targets.size();
  const Moments target = moments(n, [&](size_t i) { return double(targets[i]); });
  const Moments error =
      moments(n, [&](size_t i) { return double(targets[i]) - double(values[i]); });
  const Moments advantage =
      moments(advantages.size(), [&](size_t i) { return double(advantages[i]); });
  BatchStats stats;
  stats.explained_variance = target.variance > 0 ? 1.0 - error.variance / target.variance
                                                 : std::numeric_limits<double>::quiet_NaN();
  stats.value_target_mean = target.mean;
  stats.value_target_std = std::sqrt(target.variance);
  stats.advantage_std = std::sqrt(advantage.variance);
  return stats;
}

}  // namespace uavmarl
