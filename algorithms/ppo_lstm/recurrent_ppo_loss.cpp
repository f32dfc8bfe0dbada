#include "algorithms/ppo_lstm/recurrent_ppo_loss.h"

#include <stdexcept>

#include "algorithms/ppo/ppo_loss.h"
#include "core/env/env.h"

namespace uavmarl {

template <class S>
void ChunkBatch<S>::resize(int observation_size, int cell_size, int num_steps, int num_sequences) {
  steps = num_steps;
  sequences = num_sequences;
  const auto columns = static_cast<size_t>(num_steps) * num_sequences;
  obs.setZero(observation_size, static_cast<nn::Index>(columns));
  h0.setZero(cell_size, num_sequences);
  c0.setZero(cell_size, num_sequences);
  mask.assign(columns, 0);
  actions.assign(columns, 0);
  old_logits.setZero(kActionCount, static_cast<nn::Index>(columns));
  old_logp.assign(columns, S(0));
  advantages.assign(columns, S(0));
  value_targets.assign(columns, S(0));
}

template <class S>
RecurrentLossTerms RecurrentPpoLoss<S>::compute(LstmActorCritic<S>& net, const ChunkBatch<S>& b,
                                                const RecurrentLossSettings& s,
                                                int mean_over_steps) {
  const nn::Index columns = static_cast<nn::Index>(b.steps) * b.sequences;
  RecurrentLossTerms terms;
  for (uint8_t real : b.mask) terms.real_steps += real;
  if (terms.real_steps == 0) throw std::invalid_argument("recurrent ppo loss: no real step");
  const double inv_n = 1.0 / (mean_over_steps > 0 ? mean_over_steps : terms.real_steps);
  logp_.resize(columns);
  kl_.resize(columns);
  entropy_.resize(columns);
  coeff_.resize(columns);
  logits_grad_.setZero(kActionCount, columns);
  value_grad_.resize(1, columns);

  const auto features = net.lstm.forward(net.trunk.forward(b.obs), b.h0, b.c0, b.mask);
  new_dist_.set_logits(net.logits.forward(features));
  old_dist_.set_logits(b.old_logits);
  new_dist_.log_prob(b.actions, logp_);
  new_dist_.kl_from(old_dist_, kl_);
  new_dist_.entropy(entropy_);
  for (nn::Index j = 0; j < columns; ++j) {
    coeff_(j) = S(0);
    if (!b.mask[j]) continue;
    const SurrogateTerm term =
        ppo_surrogate(b.advantages[j], logp_(j), b.old_logp[j], s.clip_param);
    terms.policy_loss += term.loss;
    terms.kl += kl_(j);
    terms.entropy += entropy_(j);
    coeff_(j) = static_cast<S>(term.dloss_dlogp * inv_n);
  }
  new_dist_.add_log_prob_grad(b.actions, coeff_, logits_grad_);
  const auto real_steps_times = [&](double c) {
    for (nn::Index j = 0; j < columns; ++j)
      coeff_(j) = b.mask[j] ? static_cast<S>(c * inv_n) : S(0);
  };
  if (s.kl_coeff > 0) {
    real_steps_times(s.kl_coeff);
    new_dist_.add_kl_grad(old_dist_, coeff_, logits_grad_);
  }
  if (s.entropy_coeff > 0) {
    real_steps_times(-s.entropy_coeff);
    new_dist_.add_entropy_grad(coeff_, logits_grad_);
  }
  net.logits.backward(logits_grad_);

  const auto values = net.value.forward(features);
  for (nn::Index j = 0; j < columns; ++j) {
    value_grad_(0, j) = S(0);
    if (!b.mask[j]) continue;
    const ValueTerm term = ppo_value_error(values(0, j), b.value_targets[j], s.vf_clip_param);
    terms.value_loss += term.loss;
    value_grad_(0, j) = static_cast<S>(s.vf_loss_coeff * term.dloss_dvalue * inv_n);
  }
  net.value.backward(value_grad_);

  features_grad_.noalias() = net.logits.input_grad();
  features_grad_.noalias() += net.value.input_grad();
  net.lstm.backward(features_grad_);
  net.trunk.backward(net.lstm.input_grad());

  terms.policy_loss *= inv_n;
  terms.value_loss *= inv_n;
  terms.entropy *= inv_n;
  terms.kl *= inv_n;
  terms.total = terms.policy_loss + s.vf_loss_coeff * terms.value_loss -
                s.entropy_coeff * terms.entropy + s.kl_coeff * terms.kl;
  return terms;
}

template struct ChunkBatch<float>;
template struct ChunkBatch<double>;
template class RecurrentPpoLoss<float>;
template class RecurrentPpoLoss<double>;

}  // namespace uavmarl
