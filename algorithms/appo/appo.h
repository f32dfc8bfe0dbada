// APPO (algorithms/README.md, "APPO"): IMPALA's actors, queue, learner and V-trace, with RLlib's
// APPO loss (appo_loss.h): V-trace takes a target copy of the policy as its target policy,
// the policy term is PPO's clipped surrogate with clip_param on
// is_ratio x pi / mu, is_ratio = clamp(mu / pi_target, 0, 2), and an optional
// kl_coeff KL(pi_target || pi) term (use_kl_loss).
//
// Reading of RLlib (rllib/algorithms/appo/appo.py, APPO.after_train_step): the target
// network starts as the initial policy and is overwritten with the learner's policy after
// an update once the steps sampled since the last copy exceed
// num_sgd_iter x minibatch_buffer_size (1 x 1), i.e. after every update; here
// appo.target_update_freq = 1 counts those learner updates. At the same moment, with
// use_kl_loss, kl_coeff adapts to the last update's mean KL as PPO's does (x1.5 above
// twice kl_target, x0.5 below half of it). The value loss 0.5 mean((V - vs)^2) and the
// entropy bonus are IMPALA's; grad_clip 40 by global norm. Only the policy logits of the
// target matter (RLlib's target model also carries a value head, unused by the loss), so
// the target here is an actor network alone.
//
// In lock-step mode with target_update_freq 1 the sampling policy, the target and the
// learner's policy are the same weights at every update (lag 0), so ratio = 1 and APPO's
// update is IMPALA's up to rounding; they part where the lag is positive (asynchronous
// actors) or the target is older (target_update_freq > 1).
#pragma once

#include <memory>

#include "algorithms/appo/appo_config.h"
#include "algorithms/impala/impala.h"

namespace uavmarl {

class Appo final : public Impala {
 public:
  explicit Appo(const TrainContext& context);

  void save(h5::Location group) const override;
  void load(h5::Location group) override;

  double kl_coeff() const { return kl_coeff_; }
  const nn::ParameterSet<float>& target_parameters() const { return target_params_; }

 private:
  void begin_fragment(const RolloutFragment& fragment,
                      const nn::ConstMatrixMap<float>& obs) override;
  std::span<const float> vtrace_target_logp() const override;
  PolicyTerm policy_term(int k, double pg_advantage, double logp, double behaviour_logp,
                         double inv_samples, PassSums& sums) override;
  void add_policy_extras(double inv_samples, nn::MatrixRef<float> logits_grad,
                         PassSums& sums) override;
  bool computes_kl() const override { return true; }
  void after_update(const PassSums& last_pass) override;
  std::vector<std::string> extra_scalar_names() const override;
  void append_extra_scalars(const PassSums& mean, std::vector<double>& out) const override;

  AppoConfig appo_;
  nn::ParameterSet<float> target_params_;
  nn::Mlp<float> target_;
  nn::Categorical<float> target_dist_;
  nn::Vector<float> target_logp_, kl_, kl_grad_coeff_;
  double kl_coeff_ = 0.0;
  double kl_coeff_in_update_ = 0.0;  // the coefficient the last update used, for the curve
  int64_t updates_since_target_ = 0;
};

void register_appo(class Registry& registry);

}  // namespace uavmarl
