#include "spo_loss.h"

#include <cmath>

namespace spo {

uavmarl::SurrogateTerm spo_surrogate(double advantage, double logp, double logp_old, double eps) {
  const double ratio = std::exp(logp - logp_old);
  const double penalty = std::abs(advantage) / (2.0 * eps);
  const double loss = -(ratio * advantage - penalty * (ratio - 1.0) * (ratio - 1.0));
  const double dloss_dratio = -(advantage - 2.0 * penalty * (ratio - 1.0));
  return {loss, dloss_dratio * ratio};
}

}  // namespace spo
