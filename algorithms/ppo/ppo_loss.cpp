#include "algorithms/ppo/ppo_loss.h"

#include <algorithm>
#include <cmath>

namespace uavmarl {

SurrogateTerm ppo_surrogate(double advantage, double logp, double logp_old, double clip) {
  const double ratio = std::exp(logp - logp_old);
  const double unclipped = advantage * ratio;
  const double clipped = advantage * std::clamp(ratio, 1.0 - clip, 1.0 + clip);
  // The gradient flows through the unclipped term when it is the minimum (inside the
  // clip range the two are equal).
  return {-std::min(unclipped, clipped), unclipped <= clipped ? -unclipped : 0.0};
}

ValueTerm ppo_value_error(double value, double target, double vf_clip) {
  const double error = value - target;
  const double squared = error * error;
  if (vf_clip <= 0) return {squared, 2.0 * error};  // 0: no clamp
  return {std::min(squared, vf_clip), squared < vf_clip ? 2.0 * error : 0.0};
}

double adapt_kl_coeff(double coeff, double kl, double target) {
  if (kl > 2.0 * target) return coeff * 1.5;
  if (kl < 0.5 * target) return coeff * 0.5;
  return coeff;
}

}  // namespace uavmarl
