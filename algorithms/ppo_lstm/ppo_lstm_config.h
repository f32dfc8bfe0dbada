// ppo-lstm's keys (algorithms/README.md, "PPO", variant `ppo-lstm`). RLlib runs an LSTM policy as
// the same PPOConfig with model.use_lstm set, so ppo-lstm has every PPO key in its own
// section, `ppo_lstm.*` (declared by ppo_config.h, with ppo's defaults, so tuning ppo never
// changes ppo-lstm), `ppo_lstm.hidden` included: it is the dense trunk (RLlib's
// fcnet_hiddens, which the LSTM wrapper keeps in front of the LSTM). Two keys are the
// LSTM's own:
//   ppo_lstm.cell_size    256  RLlib lstm_cell_size: units of the LSTM's h and c
//   ppo_lstm.max_seq_len   20  RLlib max_seq_len: steps per training chunk (truncated BPTT)
// and ppo_lstm.vf_normalize (true), value-target normalisation as ppo-large's and mappo's.
#pragma once

#include "algorithms/ppo/ppo_config.h"
#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

struct PpoLstmConfig {
  PpoConfig ppo;
  int cell_size = 256;
  int max_seq_len = 20;
  bool vf_normalize = true;  // ppo_lstm.vf_normalize
};

// Declares ppo_lstm.*: the PPO keys and the two LSTM keys.
void declare_ppo_lstm_keys(config::Schema& schema);
PpoLstmConfig ppo_lstm_config_from(const config::Config& config);

}  // namespace uavmarl
