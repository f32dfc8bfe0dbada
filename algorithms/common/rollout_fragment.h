// One actor's rollout fragment for an off-policy learner (IMPALA, APPO): rollout_fragment_
// length steps of every environment of one actor, with what V-trace needs and nothing the
// learner recomputes (values come from the learner's critic at training time, as in the
// IMPALA paper). Samples are agent-major: agent a's step t is column a * steps + t, so
// each agent's series is contiguous for V-trace and the observations are one matrix.
//
// The value of the state after step t, V(s_{t+1}), is named by next_ref[t]:
//   kNoBootstrap          the episode terminated: no value (V-trace's discount is 0)
//   0 <= ref < samples    the observation of sample ref (the agent's next step)
//   samples + j           extra column j: the final observation of an episode cut by its
//                         time limit, or the observation after the fragment's last step
// Buffers are sized once for the worst case, so filling a fragment never allocates.
#pragma once

#include <cstdint>
#include <vector>

#include "core/env/episode_metrics.h"

namespace uavmarl {

struct RolloutFragment {
  static constexpr int kNoBootstrap = -1;

  // STEPS per agent, AGENTS (environments x fleet), ENVS environments of FLEET UAVs whose
  // episodes last at most MAX_EPISODE_STEPS.
  RolloutFragment(int steps, int envs, int fleet, int observation_size, int max_episode_steps);

  int steps = 0;
  int agents = 0;
  int envs = 0;
  int observation_size = 0;
  int samples() const { return agents * steps; }
  // Extra columns a fragment needs at most: per agent one bootstrap after the last step,
  // plus one final observation per time-out, and time-outs are at least
  // MAX_EPISODE_STEPS apart.
  static int extra_columns(int steps, int agents, int max_episode_steps);
  int extra_capacity() const { return static_cast<int>(extra_obs.size()) / observation_size; }
  // Appends OBS (observation_size floats) as an extra column; returns its reference.
  int add_extra(const float* obs);

  int actor = 0;                // the logical actor that sampled it
  int64_t weights_version = 0;  // the learner version of the weights that sampled it
  std::vector<float> obs;       // observation_size x samples, column-major
  std::vector<int> actions;
  std::vector<float> behaviour_logp;  // log mu(a | s) of the sampling policy
  std::vector<float> rewards;
  std::vector<uint8_t> terminated;
  std::vector<uint8_t> episode_end;  // terminated or truncated
  std::vector<int> next_ref;
  std::vector<float> extra_obs;  // observation_size x extra_count
  int extra_count = 0;
  std::vector<EpisodeMetrics> episodes;  // episodes that ended inside the fragment
};

}  // namespace uavmarl
