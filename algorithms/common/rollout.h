// The synchronous samplers' rollout (PPO, A2C, MAPPO and ppo-lstm; algorithms/README.md
// "Shared"): FRAGMENT steps of every agent of a VecEnv with the current policy, one shared
// by all UAVs, then GAE per agent. The critic's value of the state after each step gives
// the bootstrap, by the rule of step_end.h: of the final observation where the episode was
// truncated (time-out), 0 where it terminated, of the next observation otherwise, the
// fragment's last step (cut mid-episode) included. The policy is a RolloutModel
// (rollout_model.h), so a recurrent policy's states advance and reset with the samples.
//
// Samples are agent-major, (agent a, step t) at a * fragment + t, so each agent's steps are
// contiguous for GAE and the observations form one observation_size x samples column-major
// matrix a network can read without a copy. Every buffer is sized once, in the constructor.
//
// With a centralised critic (MAPPO) the network's input, and so what the rollout stores as
// a sample's "observation", is the VecEnv's centralised input, [observation ; global
// state] (vec_env.h), of observation_size() = VecEnv::centralised_input_size() rows; the
// actor reads its first rows. A value normaliser, when given, de-normalises every critic
// output before it is stored or bootstraps, so values(), GAE and the targets are returns.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/common/obs_normalizer.h"
#include "algorithms/common/policy_value_net.h"
#include "algorithms/common/rollout_model.h"
#include "algorithms/common/value_normalizer.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/nn/categorical.h"

namespace uavmarl {

class Rollout {
 public:
  // CENTRALISED: the network reads the VecEnv's centralised inputs (which must be enabled,
  // of OBSERVATION_SIZE floats) instead of its observations.
  Rollout(int agents, int fragment, int observation_size, bool centralised = false);

  // Steps ENVS FRAGMENT times with NET's policy, drawing every agent's action from RNG in
  // agent order at each step; adds the finished episodes and the steps taken to STATS.
  // VALUE_NORM, when not null, de-normalises the critic's outputs.
  void collect(VecEnv& envs, RolloutModel& model, Rng& rng, IterationStats& stats,
               const ValueNormalizer* value_norm = nullptr);
  // The same with a feed-forward network.
  void collect(VecEnv& envs, PolicyValueNet& net, Rng& rng, IterationStats& stats,
               const ValueNormalizer* value_norm = nullptr) {
    FeedForwardModel model(net);
    collect(envs, model, rng, stats, value_norm);
  }
  // advantages() and value_targets() from the rewards and values (compute_gae).
  void compute_gae(double gamma, double lambda);
  // (A - mean) / max(1e-4, std) over the batch (PPO).
  void standardize_advantages();
  // The stored observations, in place, by NORM's frozen scale (observation normalisation:
  // the batch then holds what the network saw while sampling).
  void normalize_observations(const ObsNormalizer& norm);

  int agents() const { return agents_; }
  int fragment() const { return fragment_; }
  int observation_size() const { return obs_size_; }
  int64_t samples() const { return samples_; }
  size_t index(int agent, int t) const { return static_cast<size_t>(agent) * fragment_ + t; }

  // observation_size x samples.
  nn::ConstMatrixMap<float> observations() const {
    return nn::ConstMatrixMap<float>(obs_.data(), obs_size_, samples_);
  }
  std::span<const float> observation(size_t k) const {
    return std::span(obs_).subspan(k * obs_size_, obs_size_);
  }
  // 5 x samples: the logits the actions were drawn from.
  nn::ConstMatrixMap<float> logits() const {
    return nn::ConstMatrixMap<float>(logits_.data(), kActionCount, samples_);
  }
  std::span<const int> actions() const { return actions_; }
  std::span<const float> log_probs() const { return logp_; }
  std::span<const float> values() const { return values_; }
  std::span<const float> next_values() const { return next_values_; }
  std::span<const float> rewards() const { return rewards_; }
  std::span<const uint8_t> episode_end() const { return episode_end_; }
  std::span<const float> advantages() const { return advantages_; }
  std::span<const float> value_targets() const { return targets_; }

 private:
  int agents_;
  int fragment_;
  int obs_size_;
  bool centralised_;
  int64_t samples_;
  std::vector<float> obs_;
  std::vector<int> actions_;
  std::vector<float> logp_;
  std::vector<float> logits_;
  std::vector<float> values_;
  std::vector<float> next_values_;
  std::vector<float> rewards_;
  std::vector<uint8_t> episode_end_;
  std::vector<float> advantages_;
  std::vector<float> targets_;
  // Acting scratch.
  std::vector<int> step_actions_;
  std::vector<int8_t> env_actions_;
  nn::Categorical<float> acting_;
};

}  // namespace uavmarl
