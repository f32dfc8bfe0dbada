#include "core/train/shaping_gamma.h"

#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl {

void check_shaping_gamma(const EnvConfig& env, double gamma, const std::string& gamma_key) {
  if (env.reward.shaping != Shaping::kPotential || env.reward.shaping_gamma == gamma) return;
  throw UsageError(
      "reward.shaping = potential needs reward.shaping_gamma equal to the "
      "learner's discount: reward.shaping_gamma = " +
      config::format_real(env.reward.shaping_gamma) + ", " + gamma_key + " = " +
      config::format_real(gamma) + "; set both to the same value");
}

}  // namespace uavmarl
