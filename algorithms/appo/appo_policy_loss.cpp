#include "algorithms/appo/appo_policy_loss.h"

#include "algorithms/appo/appo_loss.h"
#include "algorithms/common/weight_broadcast.h"  // copy_values_by_name
#include "algorithms/ppo/ppo_loss.h"             // adapt_kl_coeff
#include "core/checkpoint/parameter_io.h"
#include "core/io/attribute.h"
#include "core/io/group.h"

namespace uavmarl {

AppoPolicyLoss::AppoPolicyLoss(const AppoConfig& config, const nn::MlpSpec& target_spec,
                               int fragment_samples)
    : config_(config),
      target_(target_params_, "actor", target_spec),
      kl_coeff_(config.kl_coeff),
      kl_coeff_in_update_(config.kl_coeff) {
  target_logp_.resize(fragment_samples);
  kl_.resize(fragment_samples);
  kl_grad_coeff_.resize(fragment_samples);
}

void AppoPolicyLoss::start(const nn::ParameterSet<float>& policy) {
  copy_values_by_name(policy, target_params_);  // the target starts as the policy
}

std::span<const float> AppoPolicyLoss::begin_fragment(const RolloutFragment& fragment,
                                                      const nn::ConstMatrixMap<float>& obs,
                                                      const nn::Categorical<float>& current,
                                                      std::span<const float>) {
  target_dist_.set_logits(target_.forward(obs));
  target_dist_.log_prob(fragment.actions, target_logp_);
  current.kl_from(target_dist_, kl_);  // KL(pi_target || pi)
  return {target_logp_.data(), static_cast<size_t>(target_logp_.size())};
}

PolicyTerm AppoPolicyLoss::term(const PolicySample& s, LossSums& sums) {
  const AppoPolicyTerm term = appo_policy_term(s.pg_advantage, s.logp, s.behaviour_logp,
                                               target_logp_(s.k), config_.clip_param);
  sums.extra += term.is_ratio * s.inv_samples;
  return {term.loss, term.dloss_dlogp};
}

void AppoPolicyLoss::finish_fragment(const nn::Categorical<float>& current, double inv_samples,
                                     nn::MatrixRef<float> logits_grad, LossSums& sums) {
  sums.kl += kl_.sum() * inv_samples;
  if (config_.use_kl_loss && kl_coeff_ > 0) {
    kl_grad_coeff_.setConstant(static_cast<float>(kl_coeff_ * inv_samples));
    current.add_kl_grad(target_dist_, kl_grad_coeff_, logits_grad);
  }
}

void AppoPolicyLoss::after_update(const nn::ParameterSet<float>& policy,
                                  const LossSums& last_pass) {
  kl_coeff_in_update_ = kl_coeff_;
  if (++updates_since_target_ < config_.target_update_freq) return;
  updates_since_target_ = 0;
  copy_values_by_name(policy, target_params_);
  if (config_.use_kl_loss) kl_coeff_ = adapt_kl_coeff(kl_coeff_, last_pass.kl, config_.kl_target);
}

std::vector<std::string> AppoPolicyLoss::scalar_names() const {
  return {"kl_coeff", "is_ratio_mean"};
}

void AppoPolicyLoss::append_scalars(const LossSums& mean, std::vector<double>& out) const {
  out.push_back(config_.use_kl_loss ? kl_coeff_in_update_ : 0.0);
  out.push_back(mean.extra);
}

void AppoPolicyLoss::save(h5::Location group) const {
  nn::save_parameters(h5::require_group(group, "target"), target_params_);
  h5::write_double_attr(group, "kl_coeff", kl_coeff_);
  h5::write_int_attr(group, "updates_since_target", updates_since_target_);
}

void AppoPolicyLoss::load(h5::Location group) {
  nn::load_parameters(h5::open_group(group, "target"), target_params_);
  kl_coeff_ = h5::read_double_attr(group, "kl_coeff");
  updates_since_target_ = h5::read_int_attr(group, "updates_since_target");
}

}  // namespace uavmarl
