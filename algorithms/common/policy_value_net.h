// The network of an actor-critic algorithm, whatever its shape: observations in, the 5
// action logits and the state value out, and the loss gradients with respect to both
// back (algorithms/README.md, "Shared"). PPO, PPO-large and A2C train over this interface, so
// separate actor and critic MLPs (actor_critic.h) and a shared trunk with two heads
// (shared_trunk_net.h) plug into the same sampling and learning code. Every
// implementation keeps its buffers between calls (no allocation once a batch size has
// been seen) and registers all its tensors in one ParameterSet, which one Adam steps.
#pragma once

#include <memory>

#include "core/nn/parameter_set.h"
#include "core/nn/tensor.h"

namespace uavmarl {

struct PolicyValue {
  nn::ConstMatrixMap<float> logits;  // 5 x batch
  nn::ConstMatrixMap<float> values;  // 1 x batch
};

class PolicyValueNet {
 public:
  virtual ~PolicyValueNet() = default;

  virtual nn::ParameterSet<float>& params() = 0;
  virtual const nn::ParameterSet<float>& params() const = 0;

  // Sizes the buffers for BATCH columns (the forward passes do it themselves; this lets an
  // acting copy allocate before its first step).
  virtual void resize_batch(nn::Index batch) = 0;

  // Logits and values for the columns of OBS (observation_size x batch). OBS must stay
  // alive and unchanged until backward(); the views last until the next forward call.
  virtual PolicyValue forward(const nn::ConstMatrixRef<float>& obs) = 0;
  // Only what acting needs (logits) or what bootstrapping needs (values); either
  // invalidates the views of an earlier forward().
  virtual nn::ConstMatrixMap<float> forward_logits(const nn::ConstMatrixRef<float>& obs) = 0;
  virtual nn::ConstMatrixMap<float> forward_values(const nn::ConstMatrixRef<float>& obs) = 0;

  // After forward(): adds dL/dparameters for dL/dlogits (5 x batch) and dL/dvalues
  // (1 x batch) into the parameters' gradients.
  virtual void backward(const nn::ConstMatrixRef<float>& logits_grad,
                        const nn::ConstMatrixRef<float>& value_grad) = 0;

  // Another network over the same parameters with buffers of its own (one per acting
  // thread).
  virtual std::unique_ptr<PolicyValueNet> share_parameters() const = 0;
};

}  // namespace uavmarl
