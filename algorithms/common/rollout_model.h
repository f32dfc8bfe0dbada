// What the synchronous rollout (rollout.h) asks of the policy it samples with, so one
// rollout serves feed-forward networks (FeedForwardModel, over any PolicyValueNet) and
// recurrent ones (ppo-lstm keeps a state per agent and implements this itself).
#pragma once

#include "algorithms/common/policy_value_net.h"
#include "core/nn/tensor.h"

namespace uavmarl {

class RolloutModel {
 public:
  virtual ~RolloutModel() = default;
  // One acting step of every agent: logits and values for OBS (observation_size x agents).
  // A recurrent model advances each agent's state through it.
  virtual PolicyValue step(const nn::ConstMatrixRef<float>& obs) = 0;
  // Values for bootstrapping: OBS holds the observations of obs.cols() agents from
  // FIRST_AGENT on (a truncated episode's final observations, or the observations after
  // the fragment's last step). A recurrent model advances copies of those agents' states
  // through them and leaves the states themselves as they are.
  virtual nn::ConstMatrixMap<float> bootstrap_values(const nn::ConstMatrixRef<float>& obs,
                                                     int first_agent) = 0;
  // AGENT's episode ended with the last step: its next step starts a new one.
  virtual void end_episode(int agent) { (void)agent; }
};

// A feed-forward network: no state, so a bootstrap is a plain value forward pass.
class FeedForwardModel final : public RolloutModel {
 public:
  explicit FeedForwardModel(PolicyValueNet& net) : net_(net) {}
  PolicyValue step(const nn::ConstMatrixRef<float>& obs) override { return net_.forward(obs); }
  nn::ConstMatrixMap<float> bootstrap_values(const nn::ConstMatrixRef<float>& obs,
                                             int /*first_agent*/) override {
    return net_.forward_values(obs);
  }

 private:
  PolicyValueNet& net_;
};

}  // namespace uavmarl
