// The keys IMPALA and APPO share (algorithms/README.md, "IMPALA"), declared once under each
// algorithm's prefix (impala.*, appo.*) with RLlib's IMPALAConfig / APPOConfig defaults,
// which agree on all of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

struct ImpalaConfig {
  double lr = 5e-4;
  double gamma = 0.99;
  int rollout_fragment_length = 50;  // steps per environment per fragment
  int64_t train_batch_size = 500;    // steps per learner update, counted as count_steps_by
  int num_epochs = 1;                // passes over each batch, one Adam step each
  double entropy_coeff = 0.01;
  double vf_loss_coeff = 0.5;
  double grad_clip = 40.0;      // global norm; 0 = none
  int learner_queue_size = 16;  // fragments
  int broadcast_interval = 1;   // learner updates between weight broadcasts
  std::vector<int> hidden = {256, 256};
};

// PREFIX is "impala" or "appo".
void declare_impala_keys(config::Schema& schema, const std::string& prefix);
ImpalaConfig impala_config_from(const config::Config& config, const std::string& prefix);

}  // namespace uavmarl
