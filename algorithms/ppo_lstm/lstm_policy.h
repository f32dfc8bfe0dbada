// ppo-lstm acting in evaluation: the trunk, the LSTM and the logits head over the
// learner's weights (buffers of its own, so evaluation threads share nothing), and one
// recurrent state (h, c) per UAV, zero at every episode start (RLlib's get_initial_state).
// Each UAV carries its own state: decentralised execution with one shared policy.
#pragma once

#include "algorithms/common/action_choice.h"
#include "algorithms/ppo_lstm/lstm_actor_critic.h"
#include "core/policy.h"

namespace uavmarl {

class LstmPolicy final : public Policy {
 public:
  LstmPolicy(const LstmActorCritic<float>& net, bool stochastic);
  void begin_episode(const Env& env, uint64_t episode_seed) override;
  void act(const Env& env, std::span<const float> observations, std::span<int8_t> actions) override;

 private:
  nn::Mlp<float> trunk_;
  nn::Lstm<float> lstm_;
  nn::Dense<float> logits_;
  nn::Matrix<float> h_, c_;  // cell_size x fleet: each UAV's state
  ActionChoice choice_;
};

}  // namespace uavmarl
