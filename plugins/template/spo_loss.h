// The one thing this plug-in changes: PPO's per-sample policy loss, replaced by the
// Simple Policy Optimization objective (Xie et al. 2024, "Simple Policy Optimization"):
//   loss = -( r A - |A| / (2 eps) (r - 1)^2 ),   r = exp(logp - logp_old)
// Where PPO's clip cuts the gradient off once r leaves [1 - eps, 1 + eps], the quadratic
// penalty pulls r back toward 1 smoothly, with strength |A| / eps.
#pragma once

#include "algorithms/ppo/ppo_loss.h"

namespace spo {

// With the signature of uavmarl::ppo_surrogate (algorithms/ppo/ppo_loss.h):
// d loss / d logp = d loss / d r * r = -(A - |A| / eps (r - 1)) r.
uavmarl::SurrogateTerm spo_surrogate(double advantage, double logp, double logp_old, double eps);

}  // namespace spo
