#include "algorithms/common/rollout.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "algorithms/common/gae.h"
#include "algorithms/common/step_end.h"

namespace uavmarl {

Rollout::Rollout(int agents, int fragment, int observation_size, bool centralised)
    : agents_(agents),
      fragment_(fragment),
      obs_size_(observation_size),
      centralised_(centralised),
      samples_(static_cast<int64_t>(agents) * fragment) {
  const auto n = static_cast<size_t>(samples_);
  obs_.resize(n * obs_size_);
  actions_.resize(n);
  logp_.resize(n);
  logits_.resize(n * kActionCount);
  values_.resize(n);
  next_values_.resize(n);
  rewards_.resize(n);
  episode_end_.resize(n);
  advantages_.resize(n);
  targets_.resize(n);
  step_actions_.resize(agents_);
  env_actions_.resize(agents_);
}

void Rollout::collect(VecEnv& envs, RolloutModel& model, Rng& rng, IterationStats& stats,
                      const ValueNormalizer* value_norm) {
  const int fleet = envs.fleet_size();
  // The network's inputs: buffers sized once by the VecEnv, rewritten by every step.
  const float* inputs =
      centralised_ ? envs.centralised_inputs().data() : envs.observations().data();
  const float* final_inputs =
      centralised_ ? envs.final_centralised_inputs().data() : envs.final_observations().data();
  const auto value = [&](float raw) { return value_norm ? value_norm->denormalize(raw) : raw; };
  for (int t = 0; t < fragment_; ++t) {
    const nn::ConstMatrixMap<float> obs(inputs, obs_size_, agents_);
    const PolicyValue out = model.step(obs);
    acting_.set_logits(out.logits);
    acting_.sample(rng, step_actions_);
    for (int a = 0; a < agents_; ++a) {
      const size_t k = index(a, t);
      std::memcpy(&obs_[k * obs_size_], obs.col(a).data(), sizeof(float) * obs_size_);
      std::memcpy(&logits_[k * kActionCount], out.logits.col(a).data(),
                  sizeof(float) * kActionCount);
      actions_[k] = step_actions_[a];
      logp_[k] = acting_.log_probs()(step_actions_[a], a);
      values_[k] = value(out.values(0, a));
      if (t > 0 && !episode_end_[k - 1]) next_values_[k - 1] = values_[k];
      env_actions_[a] = static_cast<int8_t>(step_actions_[a]);
    }
    envs.step(env_actions_);
    for_each_step_end(envs, stats.episodes, [&](int e, Successor successor) {
      if (successor == Successor::kFinalObservation) {
        const nn::ConstMatrixMap<float> final_obs(
            final_inputs + static_cast<size_t>(e) * fleet * obs_size_, obs_size_, fleet);
        const auto final_values = model.bootstrap_values(final_obs, e * fleet);
        for (int i = 0; i < fleet; ++i) {
          next_values_[index(e * fleet + i, t)] = value(final_values(0, i));
        }
      }
      const bool ended = successor != Successor::kNextObservation;
      for (int i = 0; i < fleet; ++i) {
        const int a = e * fleet + i;
        const size_t k = index(a, t);
        rewards_[k] = envs.rewards()[a];
        episode_end_[k] = ended;
        if (successor == Successor::kNone) next_values_[k] = 0.0f;
        if (ended) model.end_episode(a);
      }
    });
  }
  // The fragment's last step, cut mid-episode: bootstrap from the current observation.
  const nn::ConstMatrixMap<float> obs(inputs, obs_size_, agents_);
  const auto values = model.bootstrap_values(obs, 0);
  for (int a = 0; a < agents_; ++a) {
    const size_t k = index(a, fragment_ - 1);
    if (!episode_end_[k]) next_values_[k] = value(values(0, a));
  }
  stats.env_steps += static_cast<int64_t>(fragment_) * envs.num_envs();
  stats.agent_steps += samples_;
}

void Rollout::compute_gae(double gamma, double lambda) {
  for (int a = 0; a < agents_; ++a) {
    const size_t first = index(a, 0);
    const auto span = [&](auto& v) { return std::span(v).subspan(first, fragment_); };
    uavmarl::compute_gae(span(rewards_), span(values_), span(next_values_), span(episode_end_),
                         gamma, lambda, span(advantages_), span(targets_));
  }
}

void Rollout::standardize_advantages() { uavmarl::standardize_advantages(advantages_); }

void Rollout::normalize_observations(const ObsNormalizer& norm) {
  nn::MatrixMap<float> obs(obs_.data(), obs_size_, samples_);
  norm.apply(obs, obs);
}

}  // namespace uavmarl
