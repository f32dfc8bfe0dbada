#include "core/env/vec_env.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/env/global_state.h"

namespace uavmarl {

VecEnv::VecEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
               const VecEnvOptions& options)
    : fleet_size_(config.fleet_size),
      obs_size_(Env::observation_size(config)),
      seed_(options.seed),
      numbering_(options.numbering),
      auto_reset_(options.auto_reset) {
  const int num_envs = options.num_envs;
  envs_.reserve(num_envs);
  for (int k = 0; k < num_envs; ++k) envs_.emplace_back(config, scenario);
  episodes_started_.assign(num_envs, 0);
  episode_.assign(num_envs, 0);
  episode_seed_.assign(num_envs, 0);
  serial_.assign(num_envs, 0);
  finished_episode_.assign(num_envs, 0);
  const size_t agents = static_cast<size_t>(num_envs) * fleet_size_;
  observations_.assign(agents * obs_size_, 0.0f);
  final_observations_.assign(agents * obs_size_, 0.0f);
  rewards_.assign(agents, 0.0f);
  terminated_.assign(num_envs, 0);
  truncated_.assign(num_envs, 0);
  finished_.resize(num_envs);
}

uint64_t VecEnv::episode_seed(int k, uint64_t episode) const {
  if (numbering_ == EpisodeNumbering::kEvaluation) return evaluation_episode_seed(seed_, episode);
  return uavmarl::episode_seed(seed_, static_cast<uint64_t>(k), episode);
}

void VecEnv::reset(uint64_t seed) {
  seed_ = seed;
  reset();
}

void VecEnv::reset() {
  std::fill(rewards_.begin(), rewards_.end(), 0.0f);
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
  for (int k = 0; k < num_envs(); ++k) {
    episodes_started_[k] = 0;
    const bool evaluation = numbering_ == EpisodeNumbering::kEvaluation;
    start_episode(k, evaluation ? static_cast<uint64_t>(k) : 0);
  }
}

void VecEnv::reset_env(int k, uint64_t episode) {
  if (k < 0 || k >= num_envs()) {
    throw std::out_of_range("environment " + std::to_string(k) + " of " +
                            std::to_string(num_envs()));
  }
  start_episode(k, episode);
  std::fill_n(rewards_.begin() + static_cast<std::ptrdiff_t>(k) * fleet_size_, fleet_size_, 0.0f);
  terminated_[k] = 0;
  truncated_[k] = 0;
}

void VecEnv::start_episode(int k, uint64_t episode) {
  episode_[k] = episode;
  episode_seed_[k] = episode_seed(k, episode);
  ++episodes_started_[k];
  ++serial_[k];
  envs_[k].reset(episode_seed_[k]);
  if (observer_) observer_->episode_started(k, envs_[k]);
  write_observations(k, observations_);
  if (central_size_ > 0) write_centralised(k, false);
}

void VecEnv::write_observations(int k, std::vector<float>& into) {
  const size_t block = static_cast<size_t>(fleet_size_) * obs_size_;
  envs_[k].write_observations({into.data() + static_cast<size_t>(k) * block, block});
}

void VecEnv::enable_centralised_inputs() {
  if (central_size_ > 0) return;
  central_size_ = obs_size_ + global_state_size(envs_.front().config());
  const size_t agents = static_cast<size_t>(num_envs()) * fleet_size_;
  central_.assign(agents * central_size_, 0.0f);
  final_central_.assign(agents * central_size_, 0.0f);
  for (int k = 0; k < num_envs(); ++k) write_centralised(k, false);
}

void VecEnv::write_centralised(int k, bool final_state) {
  const size_t agent0 = static_cast<size_t>(k) * fleet_size_;
  const float* obs =
      (final_state ? final_observations_ : observations_).data() + agent0 * obs_size_;
  float* out = (final_state ? final_central_ : central_).data() + agent0 * central_size_;
  for (int i = 0; i < fleet_size_; ++i) {
    float* row = out + static_cast<size_t>(i) * central_size_;
    std::memcpy(row, obs + static_cast<size_t>(i) * obs_size_, sizeof(float) * obs_size_);
    write_global_state(envs_[k], i, row + obs_size_);
  }
}

void VecEnv::step(std::span<const int8_t> actions) {
  if (!auto_reset_) {
    // Refuse before stepping anything, so a refused step changes nothing.
    for (int k = 0; k < num_envs(); ++k) {
      if (envs_[k].done()) {
        throw std::logic_error("environment " + std::to_string(k) +
                               "'s episode has ended; reset it first");
      }
    }
  }
  // On one thread, no tasks: the caller's own loop (what a one-thread arena would run anyway).
  if (num_envs() == 1 || tbb::this_task_arena::max_concurrency() == 1) {
    for (int k = 0; k < num_envs(); ++k) step_one(k, actions);
    return;
  }
  // Small grains: an environment step is under a microsecond, but episodes end at
  // different times and resets cost more, so let TBB balance.
  tbb::parallel_for(tbb::blocked_range<int>(0, num_envs(), 4), [&](const auto& range) {
    for (int k = range.begin(); k != range.end(); ++k) step_one(k, actions);
  });
}

void VecEnv::step_one(int k, std::span<const int8_t> actions) {
  Env& env = envs_[k];
  const size_t agent0 = static_cast<size_t>(k) * fleet_size_;
  const StepResult result = env.step(actions.subspan(agent0, fleet_size_),
                                     {rewards_.data() + agent0, static_cast<size_t>(fleet_size_)});
  if (observer_) observer_->stepped(k, env);
  terminated_[k] = result.terminated;
  truncated_[k] = result.truncated;
  if (!result.done()) {
    write_observations(k, observations_);
    if (central_size_ > 0) write_centralised(k, false);
    return;
  }
  write_observations(k, final_observations_);
  if (central_size_ > 0) write_centralised(k, true);  // before the reset: the final state
  finished_[k] = env.metrics();
  finished_episode_[k] = episode_[k];
  if (auto_reset_) {
    const bool evaluation = numbering_ == EpisodeNumbering::kEvaluation;
    start_episode(k, episode_[k] + (evaluation ? static_cast<uint64_t>(num_envs()) : 1));
    return;
  }
  // The episode stays ended until reset_env; its last observation is the current one too.
  write_observations(k, observations_);
  if (central_size_ > 0) write_centralised(k, false);
}

void VecEnv::check_env_state(int k, const EnvState& state) const {
  if (k < 0 || k >= num_envs()) {
    throw std::invalid_argument("VecEnv::import_env_state: no environment " + std::to_string(k));
  }
  if (state.last.done()) {
    throw std::invalid_argument("VecEnv::import_env_state: environment " + std::to_string(k) +
                                "'s episode has ended, which a VecEnv never holds between steps");
  }
  envs_[k].check_state(state);
}

void VecEnv::import_env_state(int k, const EnvState& state, uint64_t episodes_started) {
  check_env_state(k, state);
  envs_[k].import_state(state);
  episodes_started_[k] = episodes_started;
  // The episode it is playing: the last one started.
  const uint64_t nth = episodes_started > 0 ? episodes_started - 1 : 0;
  episode_[k] = numbering_ == EpisodeNumbering::kEvaluation
                    ? static_cast<uint64_t>(k) + nth * static_cast<uint64_t>(num_envs())
                    : nth;
  episode_seed_[k] = episode_seed(k, episode_[k]);
  ++serial_[k];
  const size_t agent0 = static_cast<size_t>(k) * fleet_size_;
  const size_t block = static_cast<size_t>(fleet_size_) * obs_size_;
  write_observations(k, observations_);
  std::fill_n(final_observations_.begin() + static_cast<std::ptrdiff_t>(agent0 * obs_size_), block,
              0.0f);
  if (central_size_ > 0) {
    write_centralised(k, false);
    std::fill_n(final_central_.begin() + static_cast<std::ptrdiff_t>(agent0 * central_size_),
                static_cast<size_t>(fleet_size_) * central_size_, 0.0f);
  }
  std::fill_n(rewards_.begin() + static_cast<std::ptrdiff_t>(agent0), fleet_size_, 0.0f);
  terminated_[k] = 0;
  truncated_[k] = 0;
  finished_[k] = EpisodeMetrics{};
}

}  // namespace uavmarl
