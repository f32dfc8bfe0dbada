// An actor-critic whose actor and critic share their hidden layers (RLlib's torch FC net
// with vf_share_layers, algorithms/README.md "ppo-large"): a trunk of tanh dense layers, then two
// linear heads on its last hidden layer, 5 logits and 1 value. The trunk receives the sum
// of both heads' gradients, so the value loss shapes the features the policy sees, with
// the weight the algorithm gives it (vf_loss_coeff, already in the value gradient).
// Init as the separate nets: hidden layers normc(1.0), logits head normc(0.01), value
// head normc(1.0) (algorithms/README.md), biases zero, drawn trunk first, then logits, then value.
// Tensors: trunk/<layer>/weight ..., logits/weight, logits/bias, value/weight, value/bias.
#pragma once

#include <memory>
#include <vector>

#include "algorithms/common/policy_value_net.h"
#include "core/nn/dense.h"
#include "core/nn/mlp.h"

namespace uavmarl {

class SharedTrunkActorCritic final : public PolicyValueNet {
 public:
  // HIDDEN: the trunk's layer sizes (at least one); weights drawn from Rng(init_seed).
  // PRECISION of the products of the trunk and both heads (nn/precision.h: the weights are
  // fp32 either way); copies from share_parameters() keep it.
  SharedTrunkActorCritic(int observation_size, const std::vector<int>& hidden, uint64_t init_seed,
                         nn::Precision precision = nn::Precision::kF32);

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
  SharedTrunkActorCritic(const SharedTrunkActorCritic& other);  // shares the parameters
  // The trunk's last output in bf16, or null when its last forward() ran in fp32.
  const nn::Bf16Matrix* features_bf16() const;

  std::unique_ptr<nn::ParameterSet<float>> owned_;  // null in a shared copy
  nn::ParameterSet<float>* params_;
  // In a bf16 pass the trunk's last layer also leaves its output in bf16, which both heads
  // multiply instead of rounding it once each.
  nn::Mlp<float> trunk_;               // observation -> last hidden layer (tanh)
  nn::Dense<float> logits_head_;       // -> 5 logits
  nn::Dense<float> value_head_;        // -> value
  nn::BatchMatrix<float> trunk_grad_;  // dL/d(trunk output): the sum of both heads'
};

}  // namespace uavmarl
