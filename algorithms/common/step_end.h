// The episode-end rule every sampler applies after a VecEnv step (algorithms/README.md,
// "Shared"), written once for the synchronous rollout (rollout.h) and the asynchronous
// actors (fragment_actor.h): where the value of the state after a sample, V(s_{t+1}),
// comes from.
#pragma once

#include <cstdint>
#include <vector>

#include "core/env/episode_metrics.h"
#include "core/env/vec_env.h"

namespace uavmarl {

enum class Successor : uint8_t {
  kNone,              // the episode terminated: there is no next state (value 0)
  kFinalObservation,  // cut by the time limit: the value of the episode's final observation
  kNextObservation,   // it goes on: the value of the next observation, which after the
                      // fragment's last step is the current one (the fragment's cut)
};

// A termination wins over a time-out that falls on the same step: the state is terminal.
inline Successor successor_after_step(const VecEnv& envs, int env) {
  if (envs.terminated()[env]) return Successor::kNone;
  if (envs.truncated()[env]) return Successor::kFinalObservation;
  return Successor::kNextObservation;
}

// After envs.step(): for each environment E in order, appends the metrics of the episode
// that ended there (if one did) to EPISODES and calls ON_ENV(E, successor).
template <class OnEnv>
void for_each_step_end(const VecEnv& envs, std::vector<EpisodeMetrics>& episodes, OnEnv&& on_env) {
  for (int e = 0; e < envs.num_envs(); ++e) {
    const Successor successor = successor_after_step(envs, e);
    if (successor != Successor::kNextObservation) episodes.push_back(envs.finished_metrics(e));
    on_env(e, successor);
  }
}

}  // namespace uavmarl
