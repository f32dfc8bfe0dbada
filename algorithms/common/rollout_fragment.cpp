#include "algorithms/common/rollout_fragment.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace uavmarl {

RolloutFragment::RolloutFragment(int steps_per_agent, int num_envs, int fleet, int obs_size,
                                 int max_episode_steps)
    : steps(steps_per_agent), agents(num_envs * fleet), envs(num_envs), observation_size(obs_size) {
  const auto n = static_cast<size_t>(samples());
  obs.resize(n * observation_size);
  actions.resize(n);
  behaviour_logp.resize(n);
  rewards.resize(n);
  terminated.resize(n);
  episode_end.resize(n);
  next_ref.resize(n);
  extra_obs.resize(static_cast<size_t>(extra_columns(steps, agents, max_episode_steps)) *
                   observation_size);
  episodes.reserve(static_cast<size_t>(envs) * steps);
}

int RolloutFragment::extra_columns(int steps, int agents, int max_episode_steps) {
  const int max_steps = std::max(1, max_episode_steps);
  const int timeouts = (steps + max_steps - 1) / max_steps;  // at most ceil(steps / max)
  return agents * (1 + timeouts);
}

int RolloutFragment::add_extra(const float* column) {
  if (extra_count >= extra_capacity())
    throw std::logic_error("RolloutFragment: more extra observations than sized for");
  std::memcpy(extra_obs.data() + static_cast<size_t>(extra_count) * observation_size, column,
              sizeof(float) * observation_size);
  return samples() + extra_count++;
}

}  // namespace uavmarl
