// ppo-lstm's network, as RLlib builds it for `use_lstm` (models/torch/recurrent_net.py,
// LSTMWrapper around the torch FullyConnectedNetwork), read from RLlib's source:
//   * The wrapped FC net is built with num_outputs=None, so it has no logits layer: its
//     output is the last of fcnet_hiddens, every layer tanh, normc(1.0), zero bias. That
//     is the trunk here (`ppo.hidden`).
//   * nn.LSTM(hidden.back() -> lstm_cell_size), torch's default init; no previous action
//     or reward input (lstm_use_prev_action/reward false, RLlib's default).
//   * Two heads on the LSTM output, `_logits_branch` (-> 5) and `_value_branch` (-> 1),
//     both SlimFC with xavier_uniform weights and zero bias. value_function() is
//     `_value_branch(self._features)`: the critic SHARES the trunk and the LSTM with the
//     actor. PPO's vf_share_layers=False only adds a separate value MLP inside the
//     wrapped FC net, which the wrapper never calls, so it changes nothing and is not built.
// PRECISION (nn.precision) goes to the trunk, the LSTM and the heads (lstm.h says which of
// the LSTM's products run in bf16); a double network is always double.
// Templated so that the loss can be checked by finite differences in double.
#pragma once

#include <cstdint>
#include <vector>

#include "core/nn/dense.h"
#include "core/nn/lstm.h"
#include "core/nn/mlp.h"
#include "core/nn/parameter_set.h"
#include "core/nn/precision.h"

namespace uavmarl {

template <class S>
struct LstmActorCritic {
  // Weights drawn from Rng(init_seed): trunk, LSTM, logits head, value head.
  LstmActorCritic(int observation_size, const std::vector<int>& hidden, int cell_size,
                  uint64_t init_seed, nn::Precision precision = nn::Precision::kF32);
  nn::ParameterSet<S> params;
  nn::Mlp<S> trunk;     // observation -> hidden.back(), tanh on every layer
  nn::Lstm<S> lstm;     // trunk features -> h (cell_size)
  nn::Dense<S> logits;  // h -> 5 logits
  nn::Dense<S> value;   // h -> value
};

extern template struct LstmActorCritic<float>;
extern template struct LstmActorCritic<double>;

}  // namespace uavmarl
