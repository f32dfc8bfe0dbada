#include "algorithms/common/net_policy.h"

namespace uavmarl {

NetPolicy::NetPolicy(std::unique_ptr<PolicyValueNet> net, bool stochastic, uint64_t stream_tag)
    : net_(std::move(net)), stochastic_(stochastic), stream_tag_(stream_tag) {}

void NetPolicy::begin_episode(const Env& env, uint64_t episode_seed) {
  rng_.reseed(derive_seed(episode_seed, stream_tag_));
  net_->resize_batch(env.fleet_size());
  chosen_.resize(env.fleet_size());
}

void NetPolicy::act(const Env& env, std::span<const float> observations,
                    std::span<int8_t> actions) {
  const nn::ConstMatrixMap<float> batch(observations.data(), env.observation_size(),
                                        env.fleet_size());
  distribution_.set_logits(net_->forward_logits(batch));
  if (stochastic_) {
    distribution_.sample(rng_, chosen_);
  } else {
    distribution_.argmax(chosen_);
  }
  for (size_t i = 0; i < actions.size(); ++i) actions[i] = static_cast<int8_t>(chosen_[i]);
}

}  // namespace uavmarl
