// IMPALA (algorithms/README.md, "IMPALA" and "Asynchrony"), as RLlib runs it with one
// learner: train.workers actors (ActorPool) sample fragments of rollout_fragment_length
// steps per environment with the newest weights they have received and queue them; one
// train_iteration() is one learner update: it takes whole fragments until it has
// train_batch_size steps (counted as train.count_steps_by), computes the values of every
// state with its current critic (the bootstrap values too, as the IMPALA paper's learner
// does), V-trace per agent and fragment, then num_epochs full-batch passes of
//   pi_loss + vf_loss_coeff vf_loss - entropy_coeff mean(H)
// with global-norm clipping and Adam, and publishes the weights as version v + 1 every
// broadcast_interval updates. The policy lag of each fragment (v minus the version that
// sampled it), the actors' time blocked on the full queue and the learner's time waiting
// for fragments go to the learning curve.
//
// train.deterministic = true (and --threads 1) runs actors and learner in lock-step: the
// batch's fragments are sampled with the weights of the last broadcast, then trained on,
// so the lag is (v mod broadcast_interval): 0 with the defaults; the learner's wait is then
// the time the batch took to sample, and no actor ever blocks.
//
// Checkpoints: save() holds the parameters, Adam, the weights version and the schedule's
// position (the learner draws no random numbers; the actors' generators are sampler
// state); save_sampler() every actor's environments and generator (ActorPool). Resuming
// repeats a run bit for bit in lock-step mode with broadcast_interval 1.
//
// The policy part of the loss is a VtracePolicyLoss (vtrace_policy_loss.h): IMPALA's policy
// gradient by default, APPO's clipped surrogate, target network and KL for `appo`
// (algorithms/appo/appo.h), so each algorithm's loss reads in one place.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "algorithms/common/actor_critic.h"
#include "algorithms/common/actor_pool.h"
#include "algorithms/common/rollout_fragment.h"
#include "algorithms/common/weight_broadcast.h"
#include "algorithms/impala/impala_config.h"
#include "algorithms/impala/impala_loss.h"
#include "algorithms/impala/vtrace_policy_loss.h"
#include "core/algorithm.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/train/train_keys.h"

namespace uavmarl {

class Impala final : public Algorithm {
 public:
  // PREFIX: the key section ("impala", "appo"); POLICY_LOSS: the policy part of the loss
  // (null: IMPALA's).
  explicit Impala(const TrainContext& context, const std::string& prefix = "impala",
                  std::unique_ptr<VtracePolicyLoss> policy_loss = nullptr);
  ~Impala() override;

  UAVMARL_ALGORITHM_OVERRIDES;

  int fragments_per_batch() const { return batch_fragments_; }
  int64_t weights_version() const { return version_; }
  bool asynchronous() const { return actors_->asynchronous(); }
  int actor_threads() const { return actors_->actor_threads(); }
  // Stops the actor threads (the destructor does too).
  void stop_actors() { actors_->stop(); }
  const VtracePolicyLoss& policy_loss() const { return *loss_; }
  const ImpalaConfig& config() const { return config_; }

 private:
  ImpalaConfig config_;
  TrainSettings train_;
  ActorCritic net_;
  nn::Adam<float> adam_;
  int64_t version_ = 0;             // learner updates so far
  nn::Categorical<float> current_;  // the learner's policy on the fragment being trained
  std::unique_ptr<VtracePolicyLoss> loss_;

  LossSums train_pass();
  void learn_fragment(const RolloutFragment& fragment, double inv_samples, LossSums& sums);

  int obs_size_ = 0;
  int batch_fragments_ = 1;
  int64_t fragments_consumed_ = 0;                 // the lock-step schedule's position
  std::unique_ptr<PolicyValueNet> bootstrap_net_;  // the same weights, its own buffers
  std::unique_ptr<WeightBroadcast> weights_;
  std::unique_ptr<ActorPool> actors_;
  std::vector<RolloutFragment*> batch_;
  std::chrono::steady_clock::time_point last_mark_;

  // Per-fragment scratch, sized once.
  nn::Vector<float> logp_, entropy_, coeff_;
  std::vector<float> values_, next_values_, vs_, pg_advantages_, extra_values_;
  nn::Matrix<float> logits_grad_, value_grad_;
};

void register_impala(class Registry& registry);

}  // namespace uavmarl
