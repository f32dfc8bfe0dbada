// APPO's policy part (algorithms/README.md, "APPO"), for the V-trace learner (impala.h): a
// target copy of the policy is V-trace's target policy, the policy term is PPO's clipped
// surrogate with clip_param on is_ratio x pi / mu, is_ratio = clamp(mu / pi_target, 0, 2)
// (appo_loss.h), and an optional kl_coeff KL(pi_target || pi) term (use_kl_loss).
//
// Reading of RLlib (rllib/algorithms/appo/appo.py, APPO.after_train_step): the target
// network starts as the initial policy and is overwritten with the learner's policy after
// an update once the steps sampled since the last copy exceed
// num_sgd_iter x minibatch_buffer_size (1 x 1), i.e. after every update; here
// appo.target_update_freq = 1 counts those learner updates. At the same moment, with
// use_kl_loss, kl_coeff adapts to the last update's mean KL as PPO's does (x1.5 above
// twice kl_target, x0.5 below half of it). Only the policy logits of the target matter
// (RLlib's target model also carries a value head, unused by the loss), so the target
// here is an actor network alone.
//
// In lock-step mode with target_update_freq 1 the sampling policy, the target and the
// learner's policy are the same weights at every update (lag 0), so ratio = 1 and APPO's
// update is IMPALA's up to rounding; they part where the lag is positive (asynchronous
// actors) or the target is older (target_update_freq > 1).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/appo/appo_config.h"
#include "algorithms/impala/vtrace_policy_loss.h"
#include "core/nn/mlp.h"

namespace uavmarl {

class AppoPolicyLoss final : public VtracePolicyLoss {
 public:
  // TARGET_SPEC: the learner's actor network; FRAGMENT_SAMPLES: samples per fragment.
  AppoPolicyLoss(const AppoConfig& config, const nn::MlpSpec& target_spec, int fragment_samples);

  void start(const nn::ParameterSet<float>& policy) override;
  std::span<const float> begin_fragment(const RolloutFragment& fragment,
                                        const nn::ConstMatrixMap<float>& obs,
                                        const nn::Categorical<float>& current,
                                        std::span<const float> learner_logp) override;
  PolicyTerm term(const PolicySample& sample, LossSums& sums) override;
  void finish_fragment(const nn::Categorical<float>& current, double inv_samples,
                       nn::MatrixRef<float> logits_grad, LossSums& sums) override;
  bool reports_kl() const override { return true; }
  void after_update(const nn::ParameterSet<float>& policy, const LossSums& last_pass) override;
  std::vector<std::string> scalar_names() const override;
  void append_scalars(const LossSums& mean, std::vector<double>& out) const override;
  void save(h5::Location group) const override;
  void load(h5::Location group) override;

  double kl_coeff() const { return kl_coeff_; }
  const nn::ParameterSet<float>& target_parameters() const { return target_params_; }

 private:
  AppoConfig config_;
  nn::ParameterSet<float> target_params_;
  nn::Mlp<float> target_;
  nn::Categorical<float> target_dist_;
  nn::Vector<float> target_logp_, kl_, kl_grad_coeff_;
  double kl_coeff_ = 0.0;
  double kl_coeff_in_update_ = 0.0;  // the coefficient the last update used, for the curve
  int64_t updates_since_target_ = 0;
};

}  // namespace uavmarl
