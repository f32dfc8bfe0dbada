#include "algorithms/ppo_lstm/ppo_lstm_config.h"

namespace uavmarl {

void declare_ppo_lstm_keys(config::Schema& schema) {
  using namespace config;
  // RLlib's values, as ppo-large: the LSTM and trunk are shared by policy and value, and
  // the unclamped value loss of ppo's defaults swamps the policy there.
  declare_ppo_keys(schema, "ppo_lstm", rllib_ppo_defaults(),
                   "Hidden layer sizes of the dense trunk before the LSTM, comma-separated");
  schema.add(integer_key("ppo_lstm.cell_size", 256, "units",
                         "LSTM cell size, after the ppo_lstm.hidden trunk (RLlib lstm_cell_size)")
                 .at_least(1));
  schema.add(integer_key("ppo_lstm.max_seq_len", 20, "steps",
                         "Steps per training chunk, back-propagation truncated there (RLlib "
                         "max_seq_len)")
                 .at_least(1));
}

PpoLstmConfig ppo_lstm_config_from(const config::Config& config) {
  PpoLstmConfig c;
  c.ppo = ppo_config_from(config, "ppo_lstm");
  c.cell_size = config.get_int("ppo_lstm.cell_size");
  c.max_seq_len = config.get_int("ppo_lstm.max_seq_len");
  return c;
}

}  // namespace uavmarl
