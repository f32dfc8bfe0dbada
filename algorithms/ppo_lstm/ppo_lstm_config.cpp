#include "algorithms/ppo_lstm/ppo_lstm_config.h"

#include "core/config/field_binding.h"

namespace uavmarl {

namespace {

// The two LSTM keys; the PPO keys are ppo_config.h's.
const config::FieldBindings<PpoLstmConfig>& lstm_bindings() {
  using namespace config;
  static const FieldBindings<PpoLstmConfig> b = [] {
    FieldBindings<PpoLstmConfig> b;
    b.bind(integer_field("cell_size", "units",
                         "LSTM cell size, after the ppo_lstm.hidden trunk (RLlib lstm_cell_size)")
               .at_least(1),
           &PpoLstmConfig::cell_size);
    b.bind(integer_field("max_seq_len", "steps",
                         "Steps per training chunk, back-propagation truncated there (RLlib "
                         "max_seq_len)")
               .at_least(1),
           &PpoLstmConfig::max_seq_len);
    return b;
  }();
  return b;
}

}  // namespace

void declare_ppo_lstm_keys(config::Schema& schema) {
  // ppo's working defaults, the critic's targets normalised: the LSTM and trunk are shared
  // by policy and value, and the unclamped value loss of raw returns swamps the policy there
  // (algorithms/LEARNING.md: with normalisation 99.8% success at the paper's scale).
  declare_ppo_keys(schema, "ppo_lstm", PpoConfig{},
                   "Hidden layer sizes of the dense trunk before the LSTM, comma-separated");
  lstm_bindings().declare(schema, "ppo_lstm", PpoLstmConfig{});
  declare_vf_normalize_key(schema, "ppo_lstm", true);
}

PpoLstmConfig ppo_lstm_config_from(const config::Config& config) {
  PpoLstmConfig c = lstm_bindings().read(config, "ppo_lstm");
  c.ppo = ppo_config_from(config, "ppo_lstm");
  c.vf_normalize = config.get_bool("ppo_lstm.vf_normalize");
  return c;
}

}  // namespace uavmarl
