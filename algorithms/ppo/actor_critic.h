// PPO's networks (algorithms.md, "Shared"): separate actor and critic MLPs with tanh hidden
// layers, hidden normc(1.0), logits normc(0.01), value head normc(1.0), biases zero (RLlib's
// torch FC net), in one parameter set so one Adam steps both. PpoPolicy acts with a view of
// the actor's weights and buffers of its own, so evaluation threads never share buffers.
#pragma once

#include <memory>
#include <vector>

#include "core/env/env.h"
#include "core/nn/categorical.h"
#include "core/nn/mlp.h"
#include "core/nn/parameter_set.h"
#include "core/policy.h"

namespace uavmarl {

struct ActorCritic {
  // Weights drawn from Rng(init_seed), layer by layer from the input, actor first.
  ActorCritic(int observation_size, const std::vector<int>& hidden, uint64_t init_seed);
  nn::ParameterSet<float> params;
  nn::Mlp<float> actor;   // observation -> 5 logits
  nn::Mlp<float> critic;  // observation -> value
};

class PpoPolicy final : public Policy {
 public:
  PpoPolicy(const nn::Mlp<float>& actor, bool stochastic);
  void begin_episode(const Env& env, uint64_t episode_seed) override;
  void act(const Env& env, std::span<const float> observations, std::span<int8_t> actions) override;

 private:
  nn::Mlp<float> actor_;
  nn::Categorical<float> distribution_;
  std::vector<int> chosen_;
  bool stochastic_;
  Rng rng_;
};

}  // namespace uavmarl
