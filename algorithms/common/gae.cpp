#include "algorithms/common/gae.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavmarl {

void compute_gae(std::span<const float> rewards, std::span<const float> values,
                 std::span<const float> next_values, std::span<const uint8_t> episode_end,
                 double gamma, double lambda, std::span<float> advantages,
                 std::span<float> value_targets) {
  const size_t n = rewards.size();
  if (values.size() != n || next_values.size() != n || episode_end.size() != n ||
      advantages.size() != n || value_targets.size() != n) {
    throw std::invalid_argument("compute_gae: all spans must have the same length");
  }
  double running = 0.0;  // A_{t+1}, accumulated in double for long fragments
  for (size_t k = n; k-- > 0;) {
    const double delta = rewards[k] + gamma * next_values[k] - values[k];
    running = delta + (episode_end[k] ? 0.0 : gamma * lambda * running);
    advantages[k] = static_cast<float>(running);
    value_targets[k] = static_cast<float>(running + values[k]);
  }
}

void standardize_advantages(std::span<float> advantages) {
  const double n = static_cast<double>(advantages.size());
  double sum = 0.0, squares = 0.0;
  for (float a : advantages) sum += a;
  const double mean = sum / n;
  for (float a : advantages) squares += (a - mean) * (a - mean);
  const double scale = 1.0 / std::max(1e-4, std::sqrt(squares / n));
  for (float& a : advantages) a = static_cast<float>((a - mean) * scale);
}

}  // namespace uavmarl
