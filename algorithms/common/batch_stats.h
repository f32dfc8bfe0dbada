// What a batch's value targets say about the critic, as RLlib and Stable-Baselines3 log it
// per iteration: the explained variance 1 - Var(target - V) / Var(target) of the values
// the batch was sampled with (1: perfect, 0: no better than the mean, < 0: worse), the
// targets' mean and standard deviation, and the advantages' standard deviation before
// any standardisation (the scale the policy gradient sees).
#pragma once

#include <span>

namespace uavmarl {

struct BatchStats {
  double explained_variance = 0;  // NaN when the targets have no variance
  double value_target_mean = 0;
  double value_target_std = 0;
  double advantage_std = 0;
};

BatchStats batch_stats(std::span<const float> values, std::span<const float> targets,
                       std::span<const float> advantages);

}  // namespace uavmarl
