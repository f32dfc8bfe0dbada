// IMPALA's per-sample loss terms (algorithms/README.md, "IMPALA"), apart from the networks so
// they can be checked against values worked out by hand. With pg_adv and vs from V-trace
// (constants: no gradient flows through them):
//   policy:  -logpi(a|s) pg_adv                 (mean over the batch: pi_loss)
//   value:   0.5 (V(s) - vs)^2                  (mean over the batch: vf_loss)
// total = pi_loss + vf_loss_coeff vf_loss - entropy_coeff mean(H).
#pragma once

namespace uavmarl {

struct PolicyTerm {
  double loss;
  double dloss_dlogp;  // d loss / d logpi(a|s)
};
PolicyTerm impala_policy_term(double pg_advantage, double logp);

struct VtraceValueTerm {
  double loss;          // 0.5 (V - vs)^2
  double dloss_dvalue;  // V - vs
};
VtraceValueTerm vtrace_value_term(double value, double vs);

}  // namespace uavmarl
