#include "algorithms/common/net_policy.h"

namespace uavmarl {

NetPolicy::NetPolicy(std::unique_ptr<PolicyValueNet> net, bool stochastic, uint64_t stream_tag,
                     std::shared_ptr<const ObsNormalizer> obs_norm)
    : net_(std::move(net)),
      choice_(stochastic),
      stream_tag_(stream_tag),
      obs_norm_(std::move(obs_norm)) {}

void NetPolicy::begin_episode(const Env& env, uint64_t episode_seed) {
  choice_.begin_episode(derive_seed(episode_seed, stream_tag_), env.fleet_size());
  net_->resize_batch(env.fleet_size());
  if (obs_norm_) normalized_.resize(env.observation_size(), env.fleet_size());
}

void NetPolicy::act(const Env& env, std::span<const float> observations,
                    std::span<int8_t> actions) {
  const nn::ConstMatrixMap<float> batch(observations.data(), env.observation_size(),
                                        env.fleet_size());
  if (obs_norm_) {
    obs_norm_->apply(batch, normalized_);
    choice_.choose(net_->forward_logits(normalized_), actions);
    return;
  }
  choice_.choose(net_->forward_logits(batch), actions);
}

}  // namespace uavmarl
