// APPO's own keys (algorithms/README.md, "APPO"), beside the IMPALA keys it shares under appo.*
// (declare_impala_keys): RLlib's APPOConfig defaults. RLlib's lambda_ (1.0) only applies
// with vtrace = False, which is not offered, so it has no key.
#pragma once

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

struct AppoConfig {
  double clip_param = 0.4;
  int target_update_freq = 1;  // learner updates between target-network copies
  bool use_kl_loss = false;
  double kl_coeff = 1.0;
  double kl_target = 0.01;
};

// Declares the appo.* keys, shared ones included.
void declare_appo_keys(config::Schema& schema);
AppoConfig appo_config_from(const config::Config& config);

}  // namespace uavmarl
