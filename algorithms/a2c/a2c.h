// A2C (algorithms/README.md, "A2C"), synchronous, as RLlib runs it: every logical environment
// samples a fragment of rollout_fragment_length steps with the current policy (shared
// rollout code with PPO: GAE, bootstrapping on truncation only), then ONE gradient step on
// the whole batch of all workers' fragments: the A3C loss (a2c_loss.h), global-norm
// gradient clipping, Adam. Separate actor and critic MLPs. Every buffer is sized once in
// the constructor.
//
// Learning-curve scalars: policy_loss, value_loss, entropy (reduced as the loss:
// summed by default), kl (mean KL from the sampling policy to the updated one, over the
// batch), learning_rate, grad_norm (before clipping).
#pragma once

#include <memory>
#include <vector>

#include "algorithms/a2c/a2c_config.h"
#include "algorithms/common/policy_value_net.h"
#include "algorithms/common/rollout.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/train/train_keys.h"

namespace uavmarl {

class A2c final : public Algorithm {
 public:
  explicit A2c(const TrainContext& context);

  UAVMARL_ALGORITHM_OVERRIDES;

  int64_t samples_per_iteration() const { return rollout_.samples(); }

 private:
  void learn(IterationStats& stats);

  A2cConfig config_;
  TrainSettings train_;
  Rng rng_;  // action sampling
  std::unique_ptr<PolicyValueNet> net_;
  nn::Adam<float> adam_;
  VecEnv envs_;
  Rollout rollout_;
  // Learning scratch, one column per sample.
  nn::Categorical<float> new_dist_, old_dist_;
  nn::Vector<float> logp_, entropy_, kl_, dlogp_, dvalue_, dentropy_;
  nn::Matrix<float> logits_grad_;
};

void register_a2c(class Registry& registry);

}  // namespace uavmarl
