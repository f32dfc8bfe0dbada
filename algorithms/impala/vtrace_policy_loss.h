// The policy part of the V-trace learner's loss (impala.h). The learner owns the
// networks, V-trace, the value loss and the entropy bonus; what differs between IMPALA and
// APPO is this part, each in one place: IMPALA's policy gradient (impala_policy_loss.h)
// and APPO's clipped surrogate with its target network and KL term
// (algorithms/appo/appo_policy_loss.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "algorithms/common/rollout_fragment.h"
#include "algorithms/impala/impala_loss.h"
#include "core/io/location.h"
#include "core/nn/categorical.h"
#include "core/nn/parameter_set.h"
#include "core/nn/tensor.h"

namespace uavmarl {

// Sums over one pass of the batch, each term already divided by the batch's samples.
struct LossSums {
  double policy_loss = 0, value_loss = 0, entropy = 0, kl = 0, extra = 0;
};

// What the policy term of one sample may read.
struct PolicySample {
  int k = 0;                    // the sample's column in its fragment
  double pg_advantage = 0.0;    // V-trace's
  double logp = 0.0;            // log pi(a|s), the learner's policy
  double behaviour_logp = 0.0;  // log mu(a|s), the policy that sampled it
  double inv_samples = 0.0;     // 1 / the batch's samples
};

class VtracePolicyLoss {
 public:
  virtual ~VtracePolicyLoss() = default;

  // Once, when the learner's network exists: POLICY holds its weights.
  virtual void start(const nn::ParameterSet<float>& policy) { (void)policy; }
  // Once per fragment, after the learner's forward pass over OBS: CURRENT is the learner's
  // policy there and LEARNER_LOGP its log-probabilities of the fragment's actions.
  // Returns the log-probabilities V-trace takes as its target policy's.
  virtual std::span<const float> begin_fragment(const RolloutFragment& fragment,
                                                const nn::ConstMatrixMap<float>& obs,
                                                const nn::Categorical<float>& current,
                                                std::span<const float> learner_logp) = 0;
  // A sample's policy loss and d loss / d logp; SUMS.extra may take a statistic of the
  // loss's own, already divided by the batch's samples.
  virtual PolicyTerm term(const PolicySample& sample, LossSums& sums) = 0;
  // After the fragment's terms: any further gradient into LOGITS_GRAD (CURRENT is the
  // learner's policy on the fragment) and the KL the curve reports into SUMS.kl.
  virtual void finish_fragment(const nn::Categorical<float>& current, double inv_samples,
                               nn::MatrixRef<float> logits_grad, LossSums& sums) {
    (void)current;
    (void)inv_samples;
    (void)logits_grad;
    (void)sums;
  }
  // Whether the curve's kl column is this loss's (else NaN).
  virtual bool reports_kl() const { return false; }
  // After each learner update; POLICY holds the updated weights.
  virtual void after_update(const nn::ParameterSet<float>& policy, const LossSums& last_pass) {
    (void)policy;
    (void)last_pass;
  }
  // The curve's scalars after the learner's own, in this order.
  virtual std::vector<std::string> scalar_names() const { return {}; }
  virtual void append_scalars(const LossSums& mean, std::vector<double>& out) const {
    (void)mean;
    (void)out;
  }
  // The loss's state in the learner's checkpoint group.
  virtual void save(h5::Location group) const { (void)group; }
  virtual void load(h5::Location group) { (void)group; }
};

}  // namespace uavmarl
