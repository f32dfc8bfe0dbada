#include "algorithms/ppo_lstm/lstm_policy.h"

namespace uavmarl {

LstmPolicy::LstmPolicy(const LstmActorCritic<float>& net, bool stochastic)
    : trunk_(net.trunk.share_parameters()),
      lstm_(net.lstm.share_parameters()),
      logits_(net.logits.share_parameters()),
      stochastic_(stochastic) {}

void LstmPolicy::begin_episode(const Env& env, uint64_t episode_seed) {
  rng_.reseed(derive_seed(episode_seed, 0x6c73746d));  // "lstm": own stream
  h_.setZero(lstm_.hidden_size(), env.fleet_size());
  c_.setZero(lstm_.hidden_size(), env.fleet_size());
  chosen_.resize(env.fleet_size());
}

void LstmPolicy::act(const Env& env, std::span<const float> observations,
                     std::span<int8_t> actions) {
  const nn::ConstMatrixMap<float> batch(observations.data(), env.observation_size(),
                                        env.fleet_size());
  lstm_.step(trunk_.forward(batch), h_, c_, h_, c_);
  distribution_.set_logits(logits_.forward(h_));
  if (stochastic_) {
    distribution_.sample(rng_, chosen_);
  } else {
    distribution_.argmax(chosen_);
  }
  for (size_t i = 0; i < actions.size(); ++i) actions[i] = static_cast<int8_t>(chosen_[i]);
}

}  // namespace uavmarl
