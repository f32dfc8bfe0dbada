// Generalised advantage estimation (Schulman et al. 2016), as RLlib's
// compute_advantages: for one agent's steps in time order,
//   delta_t = r_t + gamma * next_value_t - V_t
//   A_t     = delta_t + gamma * lambda * (1 - episode_end_t) * A_{t+1}
//   V_target_t = A_t + V_t
// next_value_t is the critic's value of the state after step t: of the final observation
// when the episode was truncated there (time-out: bootstrap), 0 when it terminated, and of
// the next observation otherwise (including the fragment's last step, cut mid-episode).
// The recursion stops at every episode end.
#pragma once

#include <cstdint>
#include <span>

namespace uavmarl {

void compute_gae(std::span<const float> rewards, std::span<const float> values,
                 std::span<const float> next_values, std::span<const uint8_t> episode_end,
                 double gamma, double lambda, std::span<float> advantages,
                 std::span<float> value_targets);

// PPO's per-batch advantage standardisation (algorithms/README.md): (A - mean) / max(1e-4, std).
void standardize_advantages(std::span<float> advantages);

}  // namespace uavmarl
