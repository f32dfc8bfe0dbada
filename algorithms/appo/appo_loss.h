// APPO's policy term (algorithms/README.md, "APPO"), read from RLlib's APPOTorchPolicy.loss
// (rllib/algorithms/appo/appo_torch_policy.py, vtrace = True):
//   is_ratio   = clamp(exp(log mu - log pi_target), 0, 2)     mu: the sampling policy
//   ratio      = is_ratio exp(log pi - log mu)                  pi: the learner's policy
//   loss       = -min(A ratio, A clamp(ratio, 1 - clip, 1 + clip))
// with A the V-trace pg_advantages computed with the TARGET network as V-trace's target
// policy (target_policy_logits = the target model's logits, behaviour = mu). is_ratio is a
// constant (mu is data, the target is detached), so d ratio / d log pi = ratio; the
// gradient flows where the unclipped product is the minimum, as torch.min's does (at a
// tie both branches are equal and the clamp is inactive, so the whole gradient flows).
// The value loss and the entropy bonus are IMPALA's; the KL term (use_kl_loss) is
// kl_coeff mean KL(pi_target || pi).
#pragma once

#include "algorithms/impala/impala_loss.h"

namespace uavmarl {

struct AppoPolicyTerm {
  double loss;
  double dloss_dlogp;
  double is_ratio;  // clamp(mu / pi_target, 0, 2), for the curve
};
AppoPolicyTerm appo_policy_term(double pg_advantage, double logp, double behaviour_logp,
                                double target_logp, double clip);

}  // namespace uavmarl
