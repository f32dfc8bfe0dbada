#include "algorithms/common/gae.h"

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

}  // namespace uavmarl
