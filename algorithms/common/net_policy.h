// The policy a trained actor-critic hands out (Algorithm::make_policy): acts with a view of
// the network's current weights and buffers of its own, so evaluation threads never share
// buffers. Argmax over the logits, or a sample from them drawn from an Rng reseeded per
// episode from the episode's seed and the algorithm's own stream tag.
#pragma once

#include <cstdint>
#include <memory>

#include "algorithms/common/action_choice.h"
#include "algorithms/common/obs_normalizer.h"
#include "algorithms/common/policy_value_net.h"
#include "core/policy.h"

namespace uavmarl {

class NetPolicy final : public Policy {
 public:
  // OBS_NORM, when given, normalises the observations before the network reads them (the
  // frozen scale the policy was trained with; obs_normalizer.h).
  NetPolicy(std::unique_ptr<PolicyValueNet> net, bool stochastic, uint64_t stream_tag,
            std::shared_ptr<const ObsNormalizer> obs_norm = nullptr);
  void begin_episode(const Env& env, uint64_t episode_seed) override;
  void act(const Env& env, std::span<const float> observations, std::span<int8_t> actions) override;

 private:
  std::unique_ptr<PolicyValueNet> net_;
  ActionChoice choice_;
  uint64_t stream_tag_;
  std::shared_ptr<const ObsNormalizer> obs_norm_;
  nn::Matrix<float> normalized_;  // observation_size x fleet, sized per episode
};

}  // namespace uavmarl
