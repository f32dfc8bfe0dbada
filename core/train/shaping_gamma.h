// Potential-based shaping (core/env/RULES.md section 5a) keeps the optimal policy only
// when its gamma is the learner's discount, so training refuses a mismatch rather than
// learn a subtly different problem.
#pragma once

#include <string>

#include "core/env/env_config.h"

namespace uavmarl {

// Throws UsageError naming both keys when reward.shaping = potential and
// reward.shaping_gamma differs from GAMMA (the value of the key GAMMA_KEY).
void check_shaping_gamma(const EnvConfig& env, double gamma, const std::string& gamma_key);

}  // namespace uavmarl
