#include "plugins/python/batch_env.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/eval/evaluator.h"
#include "core/exec/threads.h"

namespace uavmarl::python {
namespace {
std::atomic<uint64_t> next_batch_id{1};
}  // namespace

BatchEnv::BatchEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
                   const BatchOptions& options)
    : scenario_(std::move(scenario)),
      id_(next_batch_id.fetch_add(1)),
      fleet_size_(config.fleet_size),
      obs_size_(Env::observation_size(config)),
      auto_reset_(options.auto_reset),
      seed_(options.seed) {
  if (options.num_envs < 1) {
    throw UsageError("num_envs: " + std::to_string(options.num_envs) +
                     " environments; allowed: integer >= 1");
  }
  if (options.threads < 0) {
    throw UsageError("threads: " + std::to_string(options.threads) +
                     "; allowed: integer >= 0 (0: all cores)");
  }
  threads_ = std::min(resolve_thread_count(options.threads), options.num_envs);
  if (threads_ > 1) arena_ = std::make_unique<tbb::task_arena>(threads_);
  const int e = options.num_envs;
  envs_.reserve(e);
  for (int k = 0; k < e; ++k) envs_.emplace_back(config, scenario_);
  bounds_.reserve(e);
  for (int k = 0; k < e; ++k) bounds_.emplace_back(config);
  finished_bounds_.resize(e);
  const size_t agents = static_cast<size_t>(e) * fleet_size_;
  actions_.assign(agents, 0);
  observations_.assign(agents * obs_size_, 0.0f);
  final_observations_.assign(agents * obs_size_, 0.0f);
  rewards_.assign(agents, 0.0f);
  terminated_.assign(e, 0);
  truncated_.assign(e, 0);
  episode_.assign(e, 0);
  episode_seed_.assign(e, 0);
  serial_.assign(e, 0);
  finished_.resize(e);
  finished_episode_.assign(e, 0);
  reset(seed_);
}

void BatchEnv::reset(uint64_t seed) {
  seed_ = seed;
  for (int k = 0; k < num_envs(); ++k) reset_env(k, static_cast<uint64_t>(k));
}

void BatchEnv::reset_env(int k, uint64_t episode) {
  if (k < 0 || k >= num_envs()) {
    throw std::out_of_range("environment " + std::to_string(k) + " of " +
                            std::to_string(num_envs()));
  }
  // Episode seeds are numbered by int (evaluation_episode_seed), as in `uavmarl eval`.
  if (episode > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("episode: " + std::to_string(episode) +
                                " is beyond the last episode a seed gives (2147483647)");
  }
  start_episode(k, episode);
  std::fill_n(rewards_.begin() + static_cast<std::ptrdiff_t>(k) * fleet_size_, fleet_size_, 0.0f);
  terminated_[k] = 0;
  truncated_[k] = 0;
}

void BatchEnv::start_episode(int k, uint64_t episode) {
  // evaluation_episode_seed takes the episode as an int; 2^31 episodes is beyond any run.
  episode_[k] = episode;
  episode_seed_[k] = evaluation_episode_seed(seed_, static_cast<int>(episode));
  ++serial_[k];
  envs_[k].reset(episode_seed_[k]);
  bounds_[k].begin(envs_[k]);
  envs_[k].write_observations(obs_block(observations_, k));
}

void BatchEnv::step() {
  if (!auto_reset_) {
    // Refuse before stepping anything, so a refused step changes nothing.
    for (int k = 0; k < num_envs(); ++k) {
      if (envs_[k].done()) {
        throw std::logic_error("environment " + std::to_string(k) +
                               "'s episode has ended; reset it first");
      }
    }
  }
  if (!arena_) {
    for (int k = 0; k < num_envs(); ++k) step_one(k);
    return;
  }
  arena_->execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, num_envs(), 4), [&](const auto& range) {
      for (int k = range.begin(); k != range.end(); ++k) step_one(k);
    });
  });
}

void BatchEnv::step_one(int k) {
  Env& env = envs_[k];
  const size_t agent0 = static_cast<size_t>(k) * fleet_size_;
  const StepResult result = env.step({actions_.data() + agent0, static_cast<size_t>(fleet_size_)},
                                     {rewards_.data() + agent0, static_cast<size_t>(fleet_size_)});
  bounds_[k].observe(env);
  terminated_[k] = result.terminated;
  truncated_[k] = result.truncated;
  if (!result.done()) {
    env.write_observations(obs_block(observations_, k));
    return;
  }
  env.write_observations(obs_block(final_observations_, k));
  finished_[k] = env.metrics();
  finished_bounds_[k] = bounds_[k].bound();
  finished_episode_[k] = episode_[k];
  if (auto_reset_) {
    start_episode(k, episode_[k] + static_cast<uint64_t>(num_envs()));
  } else {
    // The episode stays ended until reset; its last observation is the current one too.
    env.write_observations(obs_block(observations_, k));
  }
}

}  // namespace uavmarl::python
