// A2C's keys (algorithms/README.md, "A2C"): RLlib's A2C/A3C defaults.
//
// Parameters (a2c.*):
//   lr 1e-4, gamma 0.99, lambda 1.0 (GAE), rollout_fragment_length 20 steps per
//   environment, entropy_coeff 0.01, vf_loss_coeff 0.5, grad_clip 40 (global norm),
//   hidden 256,256 (separate actor and critic), loss_reduction sum (RLlib's A3C torch
//   policy sums over the batch) or mean.
#pragma once

#include <vector>

#include "algorithms/a2c/a2c_loss.h"
#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

struct A2cConfig {
  double lr = 1e-4;
  double gamma = 0.99;
  double lambda = 1.0;
  int rollout_fragment_length = 20;  // steps per environment per update
  double entropy_coeff = 0.01;
  double vf_loss_coeff = 0.5;
  double grad_clip = 40.0;  // 0: none
  std::vector<int> hidden = {256, 256};
  LossReduction loss_reduction = LossReduction::kSum;
};

void declare_a2c_keys(config::Schema& schema);
A2cConfig a2c_config_from(const config::Config& config);

}  // namespace uavmarl
