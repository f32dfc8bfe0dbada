// Separate actor and critic MLPs (algorithms/README.md, "Shared"; RLlib's torch FC net with
// vf_share_layers off): tanh hidden layers, hidden normc(1.0), logits normc(0.01), value
// head normc(1.0), biases zero, in one parameter set so one Adam steps both. Tensors are
// named actor/<layer>/weight ... and critic/<layer>/... in checkpoints.
//
// A centralised critic (MAPPO) reads more than the actor: the network's input is then
// [observation ; global state] (critic_input_size rows), the actor reads its first
// observation_size rows (a view, no copy) and the critic all of them. forward_logits() also
// takes bare observations, so the trained actor acts without the global state.
#pragma once

#include <memory>
#include <vector>

#include "algorithms/common/policy_value_net.h"
#include "core/nn/mlp.h"

namespace uavmarl {

class ActorCritic final : public PolicyValueNet {
 public:
  // Weights drawn from Rng(init_seed), layer by layer from the input, actor first;
  // PRECISION of the products (nn/precision.h: the weights are fp32 either way).
  // CRITIC_INPUT_SIZE: the critic's input rows, observation_size when 0.
  ActorCritic(int observation_size, const std::vector<int>& hidden, uint64_t init_seed,
              nn::Precision precision = nn::Precision::kF32, int critic_input_size = 0);

  nn::ParameterSet<float>& params() override { return *params_; }
  const nn::ParameterSet<float>& params() const override { return *params_; }
  void resize_batch(nn::Index batch) override;
  PolicyValue forward(const nn::ConstMatrixRef<float>& obs) override;
  nn::ConstMatrixMap<float> forward_logits(const nn::ConstMatrixRef<float>& obs) override;
  nn::ConstMatrixMap<float> forward_values(const nn::ConstMatrixRef<float>& obs) override;
  void backward(const nn::ConstMatrixRef<float>& logits_grad,
                const nn::ConstMatrixRef<float>& value_grad) override;
  std::unique_ptr<PolicyValueNet> share_parameters() const override;

 private:
  ActorCritic(const ActorCritic& other);  // shares the parameters: share_parameters()

  // Owned by the original, borrowed by copies from share_parameters(), which must not
  // outlive it (as a Dense view must not outlive its set).
  std::unique_ptr<nn::ParameterSet<float>> owned_;
  nn::ParameterSet<float>* params_;
  int obs_size_;           // the actor's input: the first rows of the network's input
  nn::Mlp<float> actor_;   // observation -> 5 logits
  nn::Mlp<float> critic_;  // observation (or the centralised input) -> value
};

}  // namespace uavmarl
