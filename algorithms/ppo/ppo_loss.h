// PPO's per-sample loss terms (algorithms/README.md, "PPO"), apart from the networks so they can
// be checked against values worked out by hand:
//   surrogate:  -min(A r, A clip(r, 1 - eps, 1 + eps)),  r = exp(logp - logp_old)
//   value:      vf_coeff * clamp((V - V_target)^2, 0, vf_clip)   (vf_clip = 0: no clamp)
// and the KL coefficient's adaptation after an iteration.
#pragma once

namespace uavmarl {

struct SurrogateTerm {
  double loss;         // -min(A r, A clip(r))
  double dloss_dlogp;  // d loss / d logp: -A r where the unclipped term is the minimum, else 0
};
SurrogateTerm ppo_surrogate(double advantage, double logp, double logp_old, double clip);
// A per-sample policy loss with ppo_surrogate's arguments: what a PPO variant may replace
// (PpoVariant::surrogate; plugins/template/ is an algorithm plug-in that does).
using SurrogateFn = SurrogateTerm (*)(double advantage, double logp, double logp_old, double clip);

struct ValueTerm {
  double loss;          // clamp((V - target)^2, 0, vf_clip), before vf_coeff
  double dloss_dvalue;  // 2 (V - target) inside the clamp, 0 where it is active
};
// VF_CLIP <= 0 means no clamp.
ValueTerm ppo_value_error(double value, double target, double vf_clip);

// KL > 2 target: coeff x 1.5; KL < target / 2: coeff x 0.5; else unchanged.
double adapt_kl_coeff(double coeff, double kl, double target);

}  // namespace uavmarl
