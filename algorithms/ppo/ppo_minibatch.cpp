#include "algorithms/ppo/ppo_minibatch.h"

#include <cmath>
#include <cstring>

#include "algorithms/ppo/ppo_loss.h"

namespace uavmarl {

PpoMinibatchPart::PpoMinibatchPart(PolicyValueNet* net, std::unique_ptr<PolicyValueNet> owned,
                                   int observation_size, int capacity)
    : net_(owned ? owned.get() : net), owned_(std::move(owned)), obs_size_(observation_size) {
  obs_.resize(obs_size_, capacity);
  old_logits_.resize(kActionCount, capacity);
  logits_grad_.resize(kActionCount, capacity);
  value_grad_.resize(1, capacity);
  actions_.resize(capacity);
  logp_.resize(capacity);
  kl_.resize(capacity);
  entropy_.resize(capacity);
  coeff_.resize(capacity);
}

PpoMinibatchPart::Sums PpoMinibatchPart::accumulate_gradient(
    const Rollout& rollout, std::span<const float> value_targets, std::span<const int> indices,
    double inv_minibatch, const PpoConfig& config, double kl_coeff, SurrogateFn surrogate) {
  const int n = static_cast<int>(indices.size());
  // Views of the first n columns: the buffers keep their capacity, nothing allocates.
  auto obs = obs_.leftCols(n);
  auto old_logits = old_logits_.leftCols(n);
  auto logits_grad = logits_grad_.leftCols(n);
  auto value_grad = value_grad_.leftCols(n);
  const auto rollout_logits = rollout.logits();
  for (int j = 0; j < n; ++j) {
    const size_t k = static_cast<size_t>(indices[j]);
    std::memcpy(obs.col(j).data(), rollout.observation(k).data(), sizeof(float) * obs_size_);
    old_logits.col(j) = rollout_logits.col(static_cast<nn::Index>(k));
    actions_[j] = rollout.actions()[k];
  }
  const std::span<const int> actions(actions_.data(), n);
  auto logp = logp_.head(n);
  auto kl = kl_.head(n);
  auto entropy = entropy_.head(n);
  auto coeff = coeff_.head(n);

  Sums sums;
  const PolicyValue out = net_->forward(obs);
  new_dist_.set_logits(out.logits);
  old_dist_.set_logits(old_logits);
  new_dist_.log_prob(actions, logp);
  new_dist_.kl_from(old_dist_, kl);
  new_dist_.entropy(entropy);
  for (int j = 0; j < n; ++j) {
    const size_t k = static_cast<size_t>(indices[j]);
    const SurrogateTerm term =
        surrogate(rollout.advantages()[k], logp(j), rollout.log_probs()[k], config.clip_param);
    sums.policy_loss += term.loss * inv_minibatch;
    const double log_ratio = logp(j) - rollout.log_probs()[k];
    const double ratio = std::exp(log_ratio);
    sums.clipped += std::abs(ratio - 1.0) > config.clip_param ? inv_minibatch : 0.0;
    sums.approx_kl += ((ratio - 1.0) - log_ratio) * inv_minibatch;
    coeff(j) = static_cast<float>(term.dloss_dlogp * inv_minibatch);
  }
  logits_grad.setZero();
  new_dist_.add_log_prob_grad(actions, coeff, logits_grad);
  if (kl_coeff > 0) {
    coeff.setConstant(static_cast<float>(kl_coeff * inv_minibatch));
    new_dist_.add_kl_grad(old_dist_, coeff, logits_grad);
  }
  if (config.entropy_coeff > 0) {
    coeff.setConstant(static_cast<float>(-config.entropy_coeff * inv_minibatch));
    new_dist_.add_entropy_grad(coeff, logits_grad);
  }
  for (int j = 0; j < n; ++j) {
    const ValueTerm term = ppo_value_error(
        out.values(0, j), value_targets[static_cast<size_t>(indices[j])], config.vf_clip_param);
    sums.value_loss += term.loss * inv_minibatch;
    value_grad(0, j) = static_cast<float>(config.vf_loss_coeff * term.dloss_dvalue * inv_minibatch);
  }
  net_->backward(logits_grad, value_grad);
  sums.entropy = entropy.sum() * inv_minibatch;
  sums.kl = kl.sum() * inv_minibatch;
  return sums;
}

}  // namespace uavmarl
