// PPO's keys (algorithms/README.md, "PPO"): RLlib's PPOConfig defaults but for seven
// settings found by the ablation of algorithms/LEARNING.md (lr, lambda, batch, minibatch, epochs,
// value clamp, entropy); the preset rllib-defaults restores RLlib's values; experiments/paper/
// holds the paper's overrides (hidden 512-256-128).
//
// Each PPO variant has its keys under its own section: `ppo.*` for `ppo`, `mappo.*` for
// `mappo` (the same defaults), `ppo_large.*` (the same defaults with its own trunk, its
// critic's targets normalised) and `ppo_lstm.*` (likewise, with its own trunk and LSTM).
// A key then means one thing in a result file's stored configuration, and tuning one
// variant never changes another.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"
#include "core/nn/hidden_sizes.h"
#include "core/train/train_keys.h"

namespace uavmarl {

// Defaults: RLlib's PPOConfig but for the settings that make PPO complete missions here
// (algorithms/LEARNING.md); `--preset rllib-defaults` restores RLlib's values, shown
// after each departure.
struct PpoConfig {
  double lr = 3e-4;  // RLlib 5e-5; the paper's value
  double gamma = 0.99;
  double lambda = 0.95;              // RLlib 1.0
  int64_t train_batch_size = 16000;  // steps, counted as train.count_steps_by; RLlib 4000
  int minibatch_size = 512;          // samples; RLlib 128
  int minibatch_shards = 2;          // parts computed in parallel (ppo_minibatch.h)
  int num_epochs = 5;                // RLlib 30
  double clip_param = 0.3;
  double vf_clip_param = 0.0;  // 0: no clamp; RLlib 10
  double vf_loss_coeff = 1.0;
  double entropy_coeff = 0.01;  // RLlib 0
  double kl_coeff = 0.2;
  double kl_target = 0.01;
  double grad_clip = 0.0;                // 0: none
  int rollout_fragment_length = 0;       // 0: train_batch_size / environments
  std::vector<int> hidden = {256, 256};  // tanh hidden layers of actor and critic
};

// RLlib's PPOConfig values: what the preset rllib-defaults sets.
PpoConfig rllib_ppo_defaults();

// The keys of the variant whose section is SECTION ("ppo", "ppo_large"), with DEFAULTS;
// HIDDEN_HELP describes its network.
void declare_ppo_keys(config::Schema& schema, const std::string& section, const PpoConfig& defaults,
                      const std::string& hidden_help);
// SECTION.vf_normalize: the critic learns value targets standardised by their running
// moments (algorithms/common/value_normalizer.h). Not an RLlib key; mappo turns it on.
void declare_vf_normalize_key(config::Schema& schema, const std::string& section, bool default_on);

// SECTION.obs_normalize: the network reads observations standardised by their running
// moments and clipped (algorithms/common/obs_normalizer.h; RLlib's MeanStdFilter), off by
// default as in RLlib.
void declare_obs_normalize_key(config::Schema& schema, const std::string& section);

// Steps per environment per iteration: ppo.rollout_fragment_length, or RLlib's "auto",
// train_batch_size / environments (counted as train.count_steps_by), at least 1.
int ppo_fragment_length(const PpoConfig& config, const TrainSettings& train, int fleet_size);

PpoConfig ppo_config_from(const config::Config& config, const std::string& section);

// `ppo`'s own keys: section "ppo", hidden 256,256.
void declare_ppo_keys(config::Schema& schema);
PpoConfig ppo_config_from(const config::Config& config);

}  // namespace uavmarl
