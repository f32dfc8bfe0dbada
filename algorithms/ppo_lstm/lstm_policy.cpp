#include "algorithms/ppo_lstm/lstm_policy.h"

namespace uavmarl {

LstmPolicy::LstmPolicy(const LstmActorCritic<float>& net, bool stochastic)
    : trunk_(net.trunk.share_parameters()),
      lstm_(net.lstm.share_parameters()),
      logits_(net.logits.share_parameters()),
      choice_(stochastic) {}

void LstmPolicy::begin_episode(const Env& env, uint64_t episode_seed) {
  choice_.begin_episode(derive_seed(episode_seed, 0x6c73746d), env.fleet_size());  // "lstm"
  h_.setZero(lstm_.hidden_size(), env.fleet_size());
  c_.setZero(lstm_.hidden_size(), env.fleet_size());
}

void LstmPolicy::act(const Env& env, std::span<const float> observations,
                     std::span<int8_t> actions) {
  const nn::ConstMatrixMap<float> batch(observations.data(), env.observation_size(),
                                        env.fleet_size());
  lstm_.step(trunk_.forward(batch), h_, c_, h_, c_);
  choice_.choose(logits_.forward(h_), actions);
}

}  // namespace uavmarl
