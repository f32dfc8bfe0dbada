// PPO (algorithms/README.md, "PPO"), synchronous, as RLlib runs it: sample a fragment from every
// logical environment with the current policy (one shared by all UAVs; rollout.h: GAE with
// bootstrapping on truncation only), advantages standardised per batch, then num_epochs
// passes of floor(samples / minibatch) shuffled minibatches over the clipped surrogate,
// the clamped squared value error and the KL penalty, and after the iteration the KL
// coefficient's adaptation. Every buffer is sized once in the constructor.
//
// Three registered variants run this same code over different networks (PolicyValueNet):
//   ppo        separate actor and critic MLPs, keys ppo.*, hidden 256,256
//   ppo-large  one trunk shared by actor and critic with a logits and a value head
//              (RLlib's vf_share_layers: the trunk gets both heads' gradients, the value
//              loss weighted by vf_loss_coeff), keys ppo_large.*, hidden 512,512,256.
//   mappo      separate actor and critic MLPs, the critic centralised (algorithms/mappo/
//              mappo.h): it reads [observation ; global state], the actor the observation
//              alone; value targets optionally normalised (value_normalizer.h), keys mappo.*.
// ppo-large has its own section rather than reusing ppo.* so that a key means one thing
// in a stored configuration; its defaults are ppo's with its own trunk and value-target
// normalisation on (register_ppo).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/common/batch_stats.h"
#include "algorithms/common/normalizing_model.h"
#include "algorithms/common/obs_normalizer.h"
#include "algorithms/common/policy_value_net.h"
#include "algorithms/common/rollout.h"
#include "algorithms/common/value_normalizer.h"
#include "algorithms/ppo/ppo_config.h"
#include "algorithms/ppo/ppo_loss.h"
#include "algorithms/ppo/ppo_minibatch.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/train/train_keys.h"

namespace uavmarl {

struct PpoVariant {
  std::string section = "ppo";  // of its keys
  bool shared_trunk = false;
  bool centralised_critic = false;         // the critic reads [observation ; global state] (mappo)
  bool vf_normalize = false;               // the critic learns normalised value targets (mappo)
  bool obs_normalize = false;              // the network reads normalised observations
  SurrogateFn surrogate = &ppo_surrogate;  // the per-sample policy loss (ppo_loss.h)
};

class Ppo final : public Algorithm {
 public:
  explicit Ppo(const TrainContext& context, const PpoVariant& variant = {});

  UAVMARL_ALGORITHM_OVERRIDES;

  int fragment_length() const { return rollout_.fragment(); }
  int64_t samples_per_iteration() const { return rollout_.samples(); }

 private:
  struct LearnTotals {
    PpoMinibatchPart::Sums sums;  // over every minibatch of every epoch
    double grad_norm = 0;         // global norm before clipping, summed over minibatches
  };
  void learn(IterationStats& stats, const BatchStats& batch);
  void learn_minibatch(std::span<const int> indices, LearnTotals& totals);

  PpoConfig config_;
  TrainSettings train_;
  Rng rng_;  // action sampling and minibatch shuffles, in a fixed order
  std::unique_ptr<PolicyValueNet> net_;
  nn::Adam<float> adam_;
  VecEnv envs_;
  Rollout rollout_;
  double kl_coeff_;
  int obs_size_ = 0;       // the network's input rows: the observation, or the centralised input
  SurrogateFn surrogate_;  // the variant's per-sample policy loss

  std::vector<int> order_;  // the samples, reshuffled each epoch
  std::vector<PpoMinibatchPart> parts_;
  std::vector<PpoMinibatchPart::Sums> part_sums_;

  // vf_normalize: the running moments of the value targets, and this batch's targets
  // normalised by them (what the critic regresses on).
  std::optional<ValueNormalizer> value_norm_;
  std::vector<float> normalized_targets_;

  // obs_normalize: the observations' running moments, and the model that samples through
  // their frozen scale.
  std::shared_ptr<ObsNormalizer> obs_norm_;
  std::unique_ptr<FeedForwardModel> net_model_;
  std::unique_ptr<NormalizingModel> normalizing_model_;
};

void register_ppo(class Registry& registry);

}  // namespace uavmarl
