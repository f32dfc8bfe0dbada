#include "algorithms/common/fragment_actor.h"

#include <algorithm>
#include <cstring>

#include "algorithms/common/step_end.h"
#include "core/checkpoint/rng_io.h"
#include "core/checkpoint/vec_env_state.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/group.h"

namespace uavmarl {

FragmentActor::FragmentActor(const TrainContext& context, int index, int envs,
                             const nn::MlpSpec& actor_spec, uint64_t env_seed, uint64_t action_seed)
    : index_(index),
      envs_(context.env, context.scenario, envs, env_seed),
      rng_(action_seed),
      policy_(params_, "actor", actor_spec),
      step_actions_(envs_.agents()),
      env_actions_(envs_.agents()) {
  policy_.resize_batch(envs_.agents());
  envs_.reset();
}

void FragmentActor::sample(const WeightBroadcast& weights, RolloutFragment& fragment) {
  weights.fetch(held_, params_);
  fragment.actor = index_;
  fragment.weights_version = held_.version;
  fragment.extra_count = 0;
  fragment.episodes.clear();  // keeps its capacity
  const int obs_size = envs_.observation_size();
  const int agents = envs_.agents();
  for (int t = 0; t < fragment.steps; ++t) {
    const nn::ConstMatrixMap<float> obs(envs_.observations().data(), obs_size, agents);
    distribution_.set_logits(policy_.forward(obs));
    distribution_.sample(rng_, step_actions_);
    for (int a = 0; a < agents; ++a) {
      const size_t k = static_cast<size_t>(a) * fragment.steps + t;
      std::memcpy(&fragment.obs[k * obs_size], obs.col(a).data(), sizeof(float) * obs_size);
      fragment.actions[k] = step_actions_[a];
      fragment.behaviour_logp[k] = distribution_.log_probs()(step_actions_[a], a);
      env_actions_[a] = static_cast<int8_t>(step_actions_[a]);
    }
    envs_.step(env_actions_);
    record_step(t, fragment);
  }
  // Cut mid-episode after the last step: bootstrap from the observation reached.
  for (int a = 0; a < agents; ++a) {
    const size_t k = static_cast<size_t>(a) * fragment.steps + fragment.steps - 1;
    if (!fragment.episode_end[k])
      fragment.next_ref[k] = fragment.add_extra(&envs_.observations()[size_t(a) * obs_size]);
  }
}

void FragmentActor::record_step(int t, RolloutFragment& fragment) {
  const int fleet = envs_.fleet_size();
  const int obs_size = envs_.observation_size();
  for_each_step_end(envs_, fragment.episodes, [&](int e, Successor successor) {
    for (int i = 0; i < fleet; ++i) {
      const int a = e * fleet + i;
      const size_t k = static_cast<size_t>(a) * fragment.steps + t;
      fragment.rewards[k] = envs_.rewards()[a];
      fragment.terminated[k] = successor == Successor::kNone;
      fragment.episode_end[k] = successor != Successor::kNextObservation;
      switch (successor) {
        case Successor::kNone:
          fragment.next_ref[k] = RolloutFragment::kNoBootstrap;
          break;
        case Successor::kFinalObservation:
          fragment.next_ref[k] =
              fragment.add_extra(&envs_.final_observations()[size_t(a) * obs_size]);
          break;
        case Successor::kNextObservation:  // the next step (or the bootstrap after the last)
          fragment.next_ref[k] = static_cast<int>(k) + 1;
          break;
      }
    }
  });
}

void FragmentActor::save(h5::Location group) const {
  save_vec_env_state(h5::require_group(group, "envs"), envs_);
  save_rng(group, "rng_state", rng_);
}

void FragmentActor::load(h5::Location group) {
  load_vec_env_state(h5::open_group(group, "envs"), envs_);
  load_rng(group, "rng_state", rng_);
}

}  // namespace uavmarl
