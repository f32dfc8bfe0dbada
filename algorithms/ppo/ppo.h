// PPO (algorithms.md, "PPO"), synchronous, as RLlib runs it: sample a fragment from every
// logical environment with the current policy (one shared by all UAVs), GAE with
// bootstrapping on truncation only, advantages standardised per batch, then num_epochs
// passes of floor(samples / minibatch) shuffled minibatches over the clipped surrogate,
// the clamped squared value error and the KL penalty, and after the iteration the KL
// coefficient's adaptation. Every buffer is sized once in the constructor.
#pragma once

#include <memory>
#include <vector>

#include "algorithms/ppo/actor_critic.h"
#include "algorithms/ppo/ppo_config.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/nn/adam.h"
#include "core/train/train_keys.h"

namespace uavmarl {

class Ppo final : public Algorithm {
 public:
  explicit Ppo(const TrainContext& context);

  IterationStats train_iteration() override;
  std::vector<std::string> scalar_names() const override;
  void save(h5::Location group) const override;
  void load(h5::Location group) override;
  void save_sampler(h5::Location group) const override;
  void load_sampler(h5::Location group) override;
  std::unique_ptr<Policy> make_policy(bool stochastic) const override;

  int fragment_length() const { return fragment_; }
  int64_t samples_per_iteration() const { return samples_; }

 private:
  void sample(IterationStats& stats);
  void compute_advantages();
  void learn(IterationStats& stats);
  void learn_minibatch(std::span<const int> indices, double& policy_loss, double& value_loss,
                       double& entropy, double& kl);
  size_t sample_index(int agent, int t) const { return static_cast<size_t>(agent) * fragment_ + t; }

  PpoConfig config_;
  TrainSettings train_;
  Rng rng_;  // action sampling and minibatch shuffles, in a fixed order
  ActorCritic net_;
  nn::Adam<float> adam_;
  VecEnv envs_;
  double kl_coeff_;
  int fragment_ = 0;  // steps per environment per iteration
  int agents_ = 0;    // environments x fleet
  int obs_size_ = 0;
  int64_t samples_ = 0;  // agents x fragment

  // Rollout, agent-major: sample (agent a, step t) at a * fragment + t.
  std::vector<float> obs_;
  std::vector<int> actions_;
  std::vector<float> logp_;
  std::vector<float> old_logits_;
  std::vector<float> values_;
  std::vector<float> next_values_;
  std::vector<float> rewards_;
  std::vector<uint8_t> episode_end_;
  std::vector<float> advantages_;
  std::vector<float> targets_;
  // Acting and minibatch scratch.
  std::vector<int> step_actions_;
  std::vector<int8_t> env_actions_;
  nn::Categorical<float> acting_;
  std::vector<int> order_;
  nn::Matrix<float> mb_obs_;
  nn::Matrix<float> mb_old_logits_;
  nn::Matrix<float> logits_grad_;
  nn::Matrix<float> value_grad_;
  std::vector<int> mb_actions_;
  nn::Vector<float> mb_logp_, mb_kl_, mb_entropy_, mb_coeff_;
  nn::Categorical<float> new_dist_, old_dist_;
};

void register_ppo(class Registry& registry);

}  // namespace uavmarl
