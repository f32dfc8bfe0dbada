#include "algorithms/ppo_lstm/lstm_actor_critic.h"

#include "core/env/env.h"

namespace uavmarl {
namespace {

nn::MlpSpec trunk_spec(int observation_size, const std::vector<int>& hidden,
                       nn::Precision precision) {
  nn::MlpSpec spec;
  spec.precision = precision;
  spec.input_size = observation_size;
  spec.hidden_sizes.assign(hidden.begin(), hidden.end() - 1);
  spec.output_size = hidden.back();
  spec.output_activation = nn::Activation::kTanh;  // the FC net's last hidden layer
  return spec;
}

}  // namespace

template <class S>
LstmActorCritic<S>::LstmActorCritic(int observation_size, const std::vector<int>& hidden,
                                    int cell_size, uint64_t init_seed, nn::Precision precision)
    : trunk(params, "trunk", trunk_spec(observation_size, hidden, precision)),
      lstm(params, "lstm", hidden.back(), cell_size, true, precision),
      logits(params, "logits", cell_size, kActionCount, nn::Activation::kIdentity, true, precision),
      value(params, "value", cell_size, 1, nn::Activation::kIdentity, true, precision) {
  Rng init_rng(init_seed);
  trunk.init_normc(init_rng, S(1), S(1));
  lstm.init_pytorch_default(init_rng);
  logits.init_xavier_uniform(init_rng);
  value.init_xavier_uniform(init_rng);
}

template struct LstmActorCritic<float>;
template struct LstmActorCritic<double>;

}  // namespace uavmarl
