// PPO's keys (algorithms.md, "PPO"): RLlib's PPOConfig defaults; experiments/paper/ holds
// the paper's overrides (lr 3e-4, hidden 512-256-128).
#pragma once

#include <cstdint>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

struct PpoConfig {
  double lr = 5e-5;
  double gamma = 0.99;
  double lambda = 1.0;
  int64_t train_batch_size = 4000;  // steps, counted as train.count_steps_by
  int minibatch_size = 128;         // samples
  int num_epochs = 30;
  double clip_param = 0.3;
  double vf_clip_param = 10.0;
  double vf_loss_coeff = 1.0;
  double entropy_coeff = 0.0;
  double kl_coeff = 0.2;
  double kl_target = 0.01;
  double grad_clip = 0.0;                // 0: none
  int rollout_fragment_length = 0;       // 0: train_batch_size / environments
  std::vector<int> hidden = {256, 256};  // tanh hidden layers of actor and critic
};

void declare_ppo_keys(config::Schema& schema);
PpoConfig ppo_config_from(const config::Config& config);
// "512,256,128" -> {512, 256, 128}; throws UsageError naming KEY on anything else.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& key);

}  // namespace uavmarl
