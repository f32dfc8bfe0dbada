#include "algorithms/common/actor_critic.h"

#include "core/env/env.h"
#include "core/random/rng.h"

namespace uavmarl {

ActorCritic::ActorCritic(int observation_size, const std::vector<int>& hidden, uint64_t init_seed,
                         nn::Precision precision, int critic_input_size)
    : owned_(std::make_unique<nn::ParameterSet<float>>()),
      params_(owned_.get()),
      obs_size_(observation_size),
      actor_(*params_, "actor",
             nn::MlpSpec::tanh_net(observation_size, hidden, kActionCount, precision)),
      critic_(*params_, "critic",
              nn::MlpSpec::tanh_net(critic_input_size > 0 ? critic_input_size : observation_size,
                                    hidden, 1, precision)) {
  Rng init_rng(init_seed);
  actor_.init_normc(init_rng, 1.0f, 0.01f);
  critic_.init_normc(init_rng, 1.0f, 1.0f);
}

ActorCritic::ActorCritic(const ActorCritic& other)
    : params_(other.params_),
      obs_size_(other.obs_size_),
      actor_(other.actor_.share_parameters()),
      critic_(other.critic_.share_parameters()) {}

void ActorCritic::resize_batch(nn::Index batch) {
  actor_.resize_batch(batch);
  critic_.resize_batch(batch);
}

PolicyValue ActorCritic::forward(const nn::ConstMatrixRef<float>& obs) {
  return {actor_.forward(obs.topRows(obs_size_)), critic_.forward(obs)};
}

nn::ConstMatrixMap<float> ActorCritic::forward_logits(const nn::ConstMatrixRef<float>& obs) {
  return actor_.forward(obs.topRows(obs_size_));
}

nn::ConstMatrixMap<float> ActorCritic::forward_values(const nn::ConstMatrixRef<float>& obs) {
  return critic_.forward(obs);
}

void ActorCritic::backward(const nn::ConstMatrixRef<float>& logits_grad,
                           const nn::ConstMatrixRef<float>& value_grad) {
  actor_.backward(logits_grad);
  critic_.backward(value_grad);
}

std::unique_ptr<PolicyValueNet> ActorCritic::share_parameters() const {
  return std::unique_ptr<PolicyValueNet>(new ActorCritic(*this));
}

}  // namespace uavmarl
