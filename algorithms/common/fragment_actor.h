// One logical actor of an asynchronous actor-learner algorithm (IMPALA, APPO): its own
// environments (a VecEnv of train.envs_per_worker), its own action-sampling RNG stream and
// its own copy of the policy network, so actors run on any thread, in any order, and each
// still produces exactly the fragments its seed and its weights versions determine.
// sample() first takes the newest published weights, then fills a RolloutFragment.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/common/rollout_fragment.h"
#include "algorithms/common/weight_broadcast.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/io/location.h"
#include "core/nn/categorical.h"
#include "core/nn/mlp.h"

namespace uavmarl {

class FragmentActor {
 public:
  // ACTOR_SPEC: the learner's actor network ("actor/..." tensors of its ParameterSet).
  FragmentActor(const TrainContext& context, int index, int envs, const nn::MlpSpec& actor_spec,
                uint64_t env_seed, uint64_t action_seed);

  int index() const { return index_; }
  const VecEnv& envs() const { return envs_; }
  int64_t weights_version() const { return held_.version; }

  // Takes the newest weights from WEIGHTS, then samples FRAGMENT (sized for this actor).
  void sample(const WeightBroadcast& weights, RolloutFragment& fragment);

  // The sampler's state: environments mid-episode and the action RNG.
  void save(h5::Location group) const;
  void load(h5::Location group);

 private:
  void record_step(int t, RolloutFragment& fragment);

  int index_ = 0;
  VecEnv envs_;
  Rng rng_;
  nn::ParameterSet<float> params_;
  nn::Mlp<float> policy_;
  WeightBroadcast::Held held_;
  nn::Categorical<float> distribution_;
  std::vector<int> step_actions_;
  std::vector<int8_t> env_actions_;
};

}  // namespace uavmarl
