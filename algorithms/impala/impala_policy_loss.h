// IMPALA's policy part (algorithms/README.md, "IMPALA"): the policy gradient
// -log pi(a|s) pg_adv with V-trace's pg_advantages, the learner's own policy as V-trace's
// target policy, no KL and no statistics of its own.
#pragma once

#include "algorithms/impala/vtrace_policy_loss.h"

namespace uavmarl {

class ImpalaPolicyLoss final : public VtracePolicyLoss {
 public:
  std::span<const float> begin_fragment(const RolloutFragment&, const nn::ConstMatrixMap<float>&,
                                        const nn::Categorical<float>&,
                                        std::span<const float> learner_logp) override {
    return learner_logp;
  }
  PolicyTerm term(const PolicySample& sample, LossSums&) override {
    return impala_policy_term(sample.pg_advantage, sample.logp);
  }
};

}  // namespace uavmarl
