// One part of a PPO minibatch (algorithms/README.md, "PPO"): the gradient of the loss over some of
// the minibatch's samples, each weighted 1 / minibatch size, added into the gradients of a
// network of its own. The learner splits every minibatch into ppo.minibatch_shards parts
// (logical, like train.workers: a result depends on their number, not on --threads), runs
// them in parallel on the TBB pool and sums their gradients in a fixed order, so the sum
// is the whole minibatch's gradient and the same bits whatever the thread count. Part 0
// works on the learner's network; the others on replicas holding the same weights.
#pragma once

#include <memory>
#include <span>

#include "algorithms/common/policy_value_net.h"
#include "algorithms/common/rollout.h"
#include "algorithms/ppo/ppo_config.h"
#include "algorithms/ppo/ppo_loss.h"
#include "core/nn/categorical.h"

namespace uavmarl {

class PpoMinibatchPart {
 public:
  // NET is used, or owned when OWNED holds it; CAPACITY is the most samples of a part.
  PpoMinibatchPart(PolicyValueNet* net, std::unique_ptr<PolicyValueNet> owned, int observation_size,
                   int capacity);

  struct Sums {
    double policy_loss = 0, value_loss = 0, entropy = 0, kl = 0;  // each weighted 1 / m
    double clipped = 0;    // samples whose ratio left [1 - clip, 1 + clip], weighted 1 / m
    double approx_kl = 0;  // (r - 1) - log r, weighted 1 / m (Schulman's k3 estimator)
  };

  // Adds dL/dparameters over INDICES (samples of ROLLOUT) into net()'s gradients, which
  // the caller zeroes; INV_MINIBATCH is 1 / the whole minibatch's size. VALUE_TARGETS, one
  // per sample, are what the critic regresses on: the rollout's, or normalised ones.
  Sums accumulate_gradient(const Rollout& rollout, std::span<const float> value_targets,
                           std::span<const int> indices, double inv_minibatch,
                           const PpoConfig& config, double kl_coeff,
                           SurrogateFn surrogate = &ppo_surrogate);

  PolicyValueNet& net() { return *net_; }

 private:
  PolicyValueNet* net_;
  std::unique_ptr<PolicyValueNet> owned_;
  int obs_size_;
  nn::Matrix<float> obs_;
  nn::Matrix<float> old_logits_;
  nn::Matrix<float> logits_grad_;
  nn::Matrix<float> value_grad_;
  std::vector<int> actions_;
  nn::Vector<float> logp_, kl_, entropy_, coeff_;
  nn::Categorical<float> new_dist_, old_dist_;
};

}  // namespace uavmarl
