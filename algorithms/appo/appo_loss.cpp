#include "algorithms/appo/appo_loss.h"

#include <algorithm>
#include <cmath>

namespace uavmarl {

AppoPolicyTerm appo_policy_term(double pg_advantage, double logp, double behaviour_logp,
                                double target_logp, double clip) {
  constexpr double kMaxIsRatio = 2.0;
  const double is_ratio = std::clamp(std::exp(behaviour_logp - target_logp), 0.0, kMaxIsRatio);
  const double ratio = is_ratio * std::exp(logp - behaviour_logp);
  const double unclipped = pg_advantage * ratio;
  const double clipped = pg_advantage * std::clamp(ratio, 1.0 - clip, 1.0 + clip);
  if (unclipped <= clipped) return {-unclipped, -pg_advantage * ratio, is_ratio};
  return {-clipped, 0.0, is_ratio};
}

}  // namespace uavmarl
