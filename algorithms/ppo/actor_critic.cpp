#include "algorithms/ppo/actor_critic.h"

namespace uavmarl {
ActorCritic::ActorCritic(int observation_size, const std::vector<int>& hidden, uint64_t init_seed)
    : actor(params, "actor", nn::MlpSpec::tanh_net(observation_size, hidden, kActionCount)),
      critic(params, "critic", nn::MlpSpec::tanh_net(observation_size, hidden, 1)) {
  Rng init_rng(init_seed);
  actor.init_normc(init_rng, 1.0f, 0.01f);
  critic.init_normc(init_rng, 1.0f, 1.0f);
}

PpoPolicy::PpoPolicy(const nn::Mlp<float>& actor, bool stochastic)
    : actor_(actor.share_parameters()), stochastic_(stochastic) {}

void PpoPolicy::begin_episode(const Env& env, uint64_t episode_seed) {
  rng_.reseed(derive_seed(episode_seed, 0x70706f));  // "ppo": own stream
  actor_.resize_batch(env.fleet_size());
  chosen_.resize(env.fleet_size());
}

void PpoPolicy::act(const Env& env, std::span<const float> observations,
                    std::span<int8_t> actions) {
  const nn::ConstMatrixMap<float> batch(observations.data(), env.observation_size(),
                                        env.fleet_size());
  distribution_.set_logits(actor_.forward(batch));
  if (stochastic_) {
    distribution_.sample(rng_, chosen_);
  } else {
    distribution_.argmax(chosen_);
  }
  for (size_t i = 0; i < actions.size(); ++i) actions[i] = static_cast<int8_t>(chosen_[i]);
}

}  // namespace uavmarl
