#include "algorithms/appo/appo.h"

#include "algorithms/appo/appo_loss.h"
#include "algorithms/common/weight_broadcast.h"
#include "algorithms/ppo/ppo_loss.h"  // adapt_kl_coeff
#include "core/checkpoint/parameter_io.h"
#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/registry.h"

namespace uavmarl {

Appo::Appo(const TrainContext& context)
    : Impala(context, "appo"),
      appo_(appo_config_from(context.config)),
      target_(
          target_params_, "actor",
          nn::MlpSpec::tanh_net(Env::observation_size(context.env), config_.hidden, kActionCount)),
      kl_coeff_(appo_.kl_coeff),
      kl_coeff_in_update_(appo_.kl_coeff) {
  copy_values_by_name(net_.params(), target_params_);  // the target starts as the policy
  const auto n = static_cast<Eigen::Index>(config_.rollout_fragment_length) *
                 train_.envs_per_worker * context.env.fleet_size;
  target_logp_.resize(n);
  kl_.resize(n);
  kl_grad_coeff_.resize(n);
}

void Appo::begin_fragment(const RolloutFragment& fragment, const nn::ConstMatrixMap<float>& obs) {
  target_dist_.set_logits(target_.forward(obs));
  target_dist_.log_prob(fragment.actions, target_logp_);
  current_.kl_from(target_dist_, kl_);  // KL(pi_target || pi)
}

std::span<const float> Appo::vtrace_target_logp() const {
  return {target_logp_.data(), static_cast<size_t>(target_logp_.size())};
}

PolicyTerm Appo::policy_term(int k, double pg_advantage, double logp, double behaviour_logp,
                             double inv_samples, PassSums& sums) {
  const AppoPolicyTerm term =
      appo_policy_term(pg_advantage, logp, behaviour_logp, target_logp_(k), appo_.clip_param);
  sums.extra += term.is_ratio * inv_samples;
  return {term.loss, term.dloss_dlogp};
}

void Appo::add_policy_extras(double inv_samples, nn::MatrixRef<float> logits_grad, PassSums& sums) {
  sums.kl += kl_.sum() * inv_samples;
  if (appo_.use_kl_loss && kl_coeff_ > 0) {
    kl_grad_coeff_.setConstant(static_cast<float>(kl_coeff_ * inv_samples));
    current_.add_kl_grad(target_dist_, kl_grad_coeff_, logits_grad);
  }
}

void Appo::after_update(const PassSums& last_pass) {
  kl_coeff_in_update_ = kl_coeff_;
  if (++updates_since_target_ < appo_.target_update_freq) return;
  updates_since_target_ = 0;
  copy_values_by_name(net_.params(), target_params_);
  if (appo_.use_kl_loss) kl_coeff_ = adapt_kl_coeff(kl_coeff_, last_pass.kl, appo_.kl_target);
}

std::vector<std::string> Appo::extra_scalar_names() const { return {"kl_coeff", "is_ratio_mean"}; }

void Appo::append_extra_scalars(const PassSums& mean, std::vector<double>& out) const {
  out.push_back(appo_.use_kl_loss ? kl_coeff_in_update_ : 0.0);
  out.push_back(mean.extra);
}

void Appo::save(h5::Location group) const {
  Impala::save(group);
  nn::save_parameters(h5::require_group(group, "target"), target_params_);
  h5::write_double_attr(group, "kl_coeff", kl_coeff_);
  h5::write_int_attr(group, "updates_since_target", updates_since_target_);
}

void Appo::load(h5::Location group) {
  Impala::load(group);
  nn::load_parameters(h5::open_group(group, "target"), target_params_);
  kl_coeff_ = h5::read_double_attr(group, "kl_coeff");
  updates_since_target_ = h5::read_int_attr(group, "updates_since_target");
}

void register_appo(Registry& registry) {
  registry.add_algorithm({"appo",
                          "APPO: IMPALA with a clipped surrogate and a target network (RLlib "
                          "defaults)",
                          "appo",
                          declare_appo_keys,
                          [](const TrainContext& c) { return std::make_unique<Appo>(c); },
                          {}});
}

}  // namespace uavmarl
