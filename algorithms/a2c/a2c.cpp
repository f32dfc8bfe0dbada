#include "algorithms/a2c/a2c.h"

#include <algorithm>

#include "algorithms/common/actor_critic.h"
#include "algorithms/common/learner_checkpoint.h"
#include "algorithms/common/net_policy.h"
#include "core/checkpoint/vec_env_state.h"
#include "core/io/array.h"
#include "core/io/group.h"
#include "core/nn/grad_clip.h"
#include "core/nn/precision.h"
#include "core/registry.h"
#include "core/train/shaping_gamma.h"

namespace uavmarl {
namespace {

constexpr uint64_t kInitStream = 1, kSampleStream = 2, kEnvStream = 3;
constexpr uint64_t kPolicyStream = 0x613263;  // "a2c": the evaluation policy's own stream

}  // namespace

A2c::A2c(const TrainContext& context)
    : config_(a2c_config_from(context.config)),
      train_(train_settings_from(context.config)),
      rng_(derive_seed(context.seed, kSampleStream)),
      net_(std::make_unique<ActorCritic>(Env::observation_size(context.env), config_.hidden,
                                         derive_seed(context.seed, kInitStream),
                                         nn::precision_from(context.config))),
      adam_(net_->params()),
      envs_(context.env, context.scenario, train_.envs(), derive_seed(context.seed, kEnvStream)),
      rollout_(envs_.agents(), config_.rollout_fragment_length, envs_.observation_size()) {
  check_shaping_gamma(context.env, config_.gamma, "a2c.gamma");
  const auto n = static_cast<nn::Index>(rollout_.samples());
  for (auto* v : {&logp_, &entropy_, &kl_, &dlogp_, &dvalue_, &dentropy_}) v->resize(n);
  logits_grad_.resize(kActionCount, n);
  net_->resize_batch(n);
  envs_.reset();
}

std::vector<std::string> A2c::scalar_names() const {
  return {"policy_loss", "value_loss", "entropy", "kl", "learning_rate", "grad_norm"};
}

IterationStats A2c::train_iteration() {
  IterationStats stats;
  rollout_.collect(envs_, *net_, rng_, stats);
  rollout_.compute_gae(config_.gamma, config_.lambda);
  learn(stats);
  return stats;
}

void A2c::learn(IterationStats& stats) {
  const auto n = static_cast<size_t>(rollout_.samples());
  const auto obs = rollout_.observations();
  const auto span = [n](nn::Vector<float>& v) { return std::span(v.data(), n); };
  net_->params().zero_grad();
  const PolicyValue out = net_->forward(obs);
  new_dist_.set_logits(out.logits);
  new_dist_.log_prob(rollout_.actions(), logp_);
  new_dist_.entropy(entropy_);
  const A2cLoss loss = a2c_loss(
      span(logp_), rollout_.advantages(), std::span(out.values.data(), n), rollout_.value_targets(),
      span(entropy_), {config_.vf_loss_coeff, config_.entropy_coeff, config_.loss_reduction},
      span(dlogp_), span(dvalue_));
  logits_grad_.setZero();
  new_dist_.add_log_prob_grad(rollout_.actions(), dlogp_, logits_grad_);
  if (config_.entropy_coeff > 0) {
    dentropy_.setConstant(static_cast<float>(loss.dtotal_dentropy));
    new_dist_.add_entropy_grad(dentropy_, logits_grad_);
  }
  const nn::ConstMatrixMap<float> value_grad(dvalue_.data(), 1, dvalue_.size());
  net_->backward(logits_grad_, value_grad);
  const double grad_norm = config_.grad_clip > 0
                               ? nn::clip_by_global_norm(net_->params(), config_.grad_clip)
                               : nn::global_grad_norm(net_->params());
  adam_.step(config_.lr);

  // How far the step moved the policy on this batch: KL(sampling policy || updated).
  old_dist_.set_logits(rollout_.logits());
  new_dist_.set_logits(net_->forward_logits(obs));
  new_dist_.kl_from(old_dist_, kl_);
  stats.scalars = {loss.policy_loss, loss.value_loss, loss.entropy,
                   kl_.mean(),       config_.lr,      grad_norm};
}

void A2c::save(h5::Location group) const {
  save_learner_checkpoint(group, net_->params(), adam_, &rng_);
}

void A2c::load(h5::Location group) { load_learner_checkpoint(group, net_->params(), adam_, &rng_); }

void A2c::save_sampler(h5::Location group) const {
  save_vec_env_state(h5::require_group(group, "envs"), envs_);
}

void A2c::load_sampler(h5::Location group) {
  load_vec_env_state(h5::open_group(group, "envs"), envs_);
}

std::unique_ptr<Policy> A2c::make_policy(bool stochastic) const {
  return std::make_unique<NetPolicy>(net_->share_parameters(), stochastic, kPolicyStream);
}

void register_a2c(Registry& registry) {
  registry.add_algorithm({
      .name = "a2c",
      .description = "A2C, synchronous, separate actor and critic MLPs (RLlib defaults)",
      .key_section = "a2c",
      .declare_keys = declare_a2c_keys,
      .make = [](const TrainContext& c) { return std::make_unique<A2c>(c); },
      .relative_cost = 0.3,
  });
}

}  // namespace uavmarl
