#include "algorithms/ppo/ppo.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "algorithms/common/gae.h"
#include "algorithms/ppo/ppo_loss.h"
#include "core/env/vec_env_state.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/nn/grad_clip.h"
#include "core/nn/parameter_io.h"
#include "core/registry.h"

namespace uavmarl {
namespace {

constexpr uint64_t kInitStream = 1, kSampleStream = 2, kEnvStream = 3;

int fragment_for(const PpoConfig& c, const TrainSettings& t, int fleet) {
  if (c.rollout_fragment_length > 0) return c.rollout_fragment_length;
  const int64_t per_env = t.count_steps_by == StepCount::kEnvSteps
                              ? c.train_batch_size / t.envs()
                              : c.train_batch_size / (static_cast<int64_t>(t.envs()) * fleet);
  return static_cast<int>(std::max<int64_t>(1, per_env));  // RLlib's "auto"
}

}  // namespace

Ppo::Ppo(const TrainContext& context)
    : config_(ppo_config_from(context.config)),
      train_(train_settings_from(context.config)),
      rng_(derive_seed(context.seed, kSampleStream)),
      net_(Env::observation_size(context.env), config_.hidden,
           derive_seed(context.seed, kInitStream)),
      adam_(net_.params),
      envs_(context.env, context.scenario, train_.envs(), derive_seed(context.seed, kEnvStream)),
      kl_coeff_(config_.kl_coeff) {
  fragment_ = fragment_for(config_, train_, context.env.fleet_size);
  agents_ = envs_.agents();
  obs_size_ = envs_.observation_size();
  samples_ = static_cast<int64_t>(agents_) * fragment_;
  if (samples_ < config_.minibatch_size) {
    throw UsageError("ppo.minibatch_size = " + std::to_string(config_.minibatch_size) +
                     " is larger than an iteration's " + std::to_string(samples_) +
                     " samples (ppo.train_batch_size, train.workers x train.envs_per_worker, "
                     "fleet.size); allowed: at most " +
                     std::to_string(samples_));
  }
  const auto n = static_cast<size_t>(samples_);
  obs_.resize(n * obs_size_);
  actions_.resize(n);
  logp_.resize(n);
  old_logits_.resize(n * kActionCount);
  values_.resize(n);
  next_values_.resize(n);
  rewards_.resize(n);
  episode_end_.resize(n);
  advantages_.resize(n);
  targets_.resize(n);
  step_actions_.resize(agents_);
  env_actions_.resize(agents_);
  order_.resize(n);
  const int m = config_.minibatch_size;
  mb_obs_.resize(obs_size_, m);
  mb_old_logits_.resize(kActionCount, m);
  logits_grad_.resize(kActionCount, m);
  value_grad_.resize(1, m);
  mb_actions_.resize(m);
  mb_logp_.resize(m);
  mb_kl_.resize(m);
  mb_entropy_.resize(m);
  mb_coeff_.resize(m);
  envs_.reset();
}

std::vector<std::string> Ppo::scalar_names() const {
  return {"policy_loss", "value_loss", "entropy", "kl", "learning_rate", "kl_coeff"};
}

IterationStats Ppo::train_iteration() {
  IterationStats stats;
  sample(stats);
  compute_advantages();
  learn(stats);
  return stats;
}

void Ppo::sample(IterationStats& stats) {
  const int fleet = envs_.fleet_size();
  for (int t = 0; t < fragment_; ++t) {
    const nn::ConstMatrixMap<float> obs(envs_.observations().data(), obs_size_, agents_);
    const auto logits = net_.actor.forward(obs);
    acting_.set_logits(logits);
    acting_.sample(rng_, step_actions_);
    const auto values = net_.critic.forward(obs);
    for (int a = 0; a < agents_; ++a) {
      const size_t k = sample_index(a, t);
      std::memcpy(&obs_[k * obs_size_], obs.col(a).data(), sizeof(float) * obs_size_);
      std::memcpy(&old_logits_[k * kActionCount], logits.col(a).data(),
                  sizeof(float) * kActionCount);
      actions_[k] = step_actions_[a];
      logp_[k] = acting_.log_probs()(step_actions_[a], a);
      values_[k] = values(0, a);
      if (t > 0 && !episode_end_[k - 1]) next_values_[k - 1] = values(0, a);
      env_actions_[a] = static_cast<int8_t>(step_actions_[a]);
    }
    envs_.step(env_actions_);
    for (int e = 0; e < envs_.num_envs(); ++e) {
      const bool ended = envs_.terminated()[e] || envs_.truncated()[e];
      if (ended) stats.episodes.push_back(envs_.finished_metrics(e));
      if (envs_.truncated()[e]) {  // time-out: bootstrap from the final observation
        const nn::ConstMatrixMap<float> final_obs(
            envs_.final_observations().data() + static_cast<size_t>(e) * fleet * obs_size_,
            obs_size_, fleet);
        const auto final_values = net_.critic.forward(final_obs);
        for (int i = 0; i < fleet; ++i)
          next_values_[sample_index(e * fleet + i, t)] = final_values(0, i);
      }
      for (int i = 0; i < fleet; ++i) {
        const size_t k = sample_index(e * fleet + i, t);
        rewards_[k] = envs_.rewards()[e * fleet + i];
        episode_end_[k] = ended;
        if (envs_.terminated()[e]) next_values_[k] = 0.0f;
      }
    }
  }
  // The fragment's last step, cut mid-episode: bootstrap from the current observation.
  const nn::ConstMatrixMap<float> obs(envs_.observations().data(), obs_size_, agents_);
  const auto values = net_.critic.forward(obs);
  for (int a = 0; a < agents_; ++a) {
    const size_t k = sample_index(a, fragment_ - 1);
    if (!episode_end_[k]) next_values_[k] = values(0, a);
  }
  stats.env_steps = static_cast<int64_t>(fragment_) * envs_.num_envs();
  stats.agent_steps = samples_;
}

void Ppo::compute_advantages() {
  for (int a = 0; a < agents_; ++a) {
    const size_t first = sample_index(a, 0);
    const auto span = [&](auto& v) { return std::span(v).subspan(first, fragment_); };
    compute_gae(span(rewards_), span(values_), span(next_values_), span(episode_end_),
                config_.gamma, config_.lambda, span(advantages_), span(targets_));
  }
  double sum = 0.0, squares = 0.0;
  for (float a : advantages_) sum += a;
  const double mean = sum / samples_;
  for (float a : advantages_) squares += (a - mean) * (a - mean);
  const double scale = 1.0 / std::max(1e-4, std::sqrt(squares / samples_));
  for (float& a : advantages_) a = static_cast<float>((a - mean) * scale);
}

void Ppo::learn(IterationStats& stats) {
  const int m = config_.minibatch_size;
  const int64_t minibatches = samples_ / m;
  double policy_loss = 0, value_loss = 0, entropy = 0, kl = 0;
  for (size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int>(k);
  for (int epoch = 0; epoch < config_.num_epochs; ++epoch) {
    for (size_t k = order_.size() - 1; k > 0; --k) {  // reshuffle each epoch
      std::swap(order_[k], order_[rng_.below(static_cast<uint32_t>(k + 1))]);
    }
    for (int64_t b = 0; b < minibatches; ++b) {
      learn_minibatch(std::span(order_).subspan(b * m, m), policy_loss, value_loss, entropy, kl);
    }
  }
  const double updates = std::max<int64_t>(1, minibatches * config_.num_epochs);
  const double mean_kl = kl / updates;
  stats.scalars = {policy_loss / updates,
                   value_loss / updates,
                   entropy / updates,
                   mean_kl,
                   config_.lr,
                   kl_coeff_};
  kl_coeff_ = adapt_kl_coeff(kl_coeff_, mean_kl, config_.kl_target);  // RLlib's, on the mean KL
}

void Ppo::learn_minibatch(std::span<const int> indices, double& policy_loss, double& value_loss,
                          double& entropy, double& kl) {
  const int m = static_cast<int>(indices.size());
  for (int j = 0; j < m; ++j) {
    const size_t k = static_cast<size_t>(indices[j]);
    std::memcpy(mb_obs_.col(j).data(), &obs_[k * obs_size_], sizeof(float) * obs_size_);
    std::memcpy(mb_old_logits_.col(j).data(), &old_logits_[k * kActionCount],
                sizeof(float) * kActionCount);
    mb_actions_[j] = actions_[k];
  }
  net_.params.zero_grad();
  new_dist_.set_logits(net_.actor.forward(mb_obs_));
  old_dist_.set_logits(mb_old_logits_);
  new_dist_.log_prob(mb_actions_, mb_logp_);
  new_dist_.kl_from(old_dist_, mb_kl_);
  new_dist_.entropy(mb_entropy_);
  const double inv_m = 1.0 / m;
  for (int j = 0; j < m; ++j) {
    const size_t k = static_cast<size_t>(indices[j]);
    const SurrogateTerm term =
        ppo_surrogate(advantages_[k], mb_logp_(j), logp_[k], config_.clip_param);
    policy_loss += term.loss * inv_m;
    mb_coeff_(j) = static_cast<float>(term.dloss_dlogp * inv_m);
  }
  logits_grad_.setZero();
  new_dist_.add_log_prob_grad(mb_actions_, mb_coeff_, logits_grad_);
  if (kl_coeff_ > 0) {
    mb_coeff_.setConstant(static_cast<float>(kl_coeff_ * inv_m));
    new_dist_.add_kl_grad(old_dist_, mb_coeff_, logits_grad_);
  }
  if (config_.entropy_coeff > 0) {
    mb_coeff_.setConstant(static_cast<float>(-config_.entropy_coeff * inv_m));
    new_dist_.add_entropy_grad(mb_coeff_, logits_grad_);
  }
  net_.actor.backward(logits_grad_);

  const auto values = net_.critic.forward(mb_obs_);
  for (int j = 0; j < m; ++j) {
    const ValueTerm term = ppo_value_error(values(0, j), targets_[static_cast<size_t>(indices[j])],
                                           config_.vf_clip_param);
    value_loss += term.loss * inv_m;
    value_grad_(0, j) = static_cast<float>(config_.vf_loss_coeff * term.dloss_dvalue * inv_m);
  }
  net_.critic.backward(value_grad_);
  if (config_.grad_clip > 0)
    nn::clip_by_global_norm(net_.params, static_cast<float>(config_.grad_clip));
  adam_.step(config_.lr);
  entropy += mb_entropy_.mean();
  kl += mb_kl_.mean();
}

void Ppo::save(h5::Location group) const {
  nn::save_parameters(h5::require_group(group, "parameters"), net_.params);
  nn::save_adam_state(h5::require_group(group, "adam"), adam_);
  const auto& state = rng_.state();
  h5::write_array<uint64_t>(group, "rng_state", state.data(), {state.size()});
  h5::write_double_attr(group, "kl_coeff", kl_coeff_);
}

void Ppo::load(h5::Location group) {
  nn::load_parameters(h5::open_group(group, "parameters"), net_.params);
  nn::load_adam_state(h5::open_group(group, "adam"), adam_);
  const auto state = h5::read_array<uint64_t>(group, "rng_state");
  Rng::State s{};
  std::copy_n(state.data.begin(), std::min(state.data.size(), s.size()), s.begin());
  rng_.set_state(s);
  kl_coeff_ = h5::read_double_attr(group, "kl_coeff");
}

void Ppo::save_sampler(h5::Location group) const {
  save_vec_env_state(h5::require_group(group, "envs"), envs_);
}

void Ppo::load_sampler(h5::Location group) {
  load_vec_env_state(h5::open_group(group, "envs"), envs_);
}

std::unique_ptr<Policy> Ppo::make_policy(bool stochastic) const {
  return std::make_unique<PpoPolicy>(net_.actor, stochastic);
}

void register_ppo(Registry& registry) {
  registry.add_algorithm({"ppo",
                          "PPO, separate actor and critic MLPs (RLlib defaults)",
                          declare_ppo_keys,
                          [](const TrainContext& c) { return std::make_unique<Ppo>(c); },
                          {}});
}

}  // namespace uavmarl
