#include "plugins/python/batch_env.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/exec/threads.h"

namespace uavmarl::python {
namespace {

std::atomic<uint64_t> next_batch_id{1};

const BatchOptions& checked(const BatchOptions& options) {
  if (options.num_envs < 1) {
    throw UsageError("num_envs: " + std::to_string(options.num_envs) +
                     " environments; allowed: integer >= 1");
  }
  if (options.threads < 0) {
    throw UsageError("threads: " + std::to_string(options.threads) +
                     "; allowed: integer >= 0 (0: all cores)");
  }
  return options;
}

VecEnvOptions runner_options(const BatchOptions& options) {
  return VecEnvOptions{options.num_envs, options.seed, EpisodeNumbering::kEvaluation,
                       options.auto_reset};
}

}  // namespace

BatchEnv::BatchEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
                   const BatchOptions& options)
    : scenario_(std::move(scenario)),
      id_(next_batch_id.fetch_add(1)),
      threads_(std::min(resolve_thread_count(checked(options).threads), options.num_envs)),
      bounds_(static_cast<size_t>(options.num_envs), MissionBoundTracker(config)),
      finished_bounds_(static_cast<size_t>(options.num_envs)),
      vec_(config, scenario_, runner_options(options)),
      arena_(std::make_unique<tbb::task_arena>(threads_)),
      actions_(static_cast<size_t>(vec_.agents()), 0) {
  vec_.set_observer(this);
  vec_.reset();
}

void BatchEnv::reset(uint64_t seed) { vec_.reset(seed); }

void BatchEnv::reset_env(int k, uint64_t episode) {
  // The runner refuses another K (std::out_of_range); the episode's range is this API's.
  if (episode > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("episode: " + std::to_string(episode) +
                                " is beyond the last episode a seed gives (2147483647)");
  }
  vec_.reset_env(k, episode);
}

void BatchEnv::step() {
  arena_->execute([&] { vec_.step(actions_); });
}

}  // namespace uavmarl::python
