// Runs E evaluation episodes of one policy, in parallel on the current TBB arena.
// Episode e is seeded evaluation_episode_seed(seed, e) (the one rule of
// core/env/episode_seeds.h) and played by a policy instance that begin_episode() resets with
// that seed, so results do not depend on threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/env/episode_metrics.h"
#include "core/env/episode_seeds.h"
#include "core/eval/mission_bound.h"
#include "core/eval/trajectory.h"
#include "core/policy.h"

namespace uavmarl {

struct EvaluationOptions {
  int episodes = 100;
  int record = 0;  // trajectories of the first `record` episodes
  uint64_t seed = 0;
  bool stochastic = false;
  // Set to true from elsewhere (a signal) to stop at the next episode boundary.
  const std::atomic<bool>* stop = nullptr;
  // Called (from worker threads, serialised) as episodes finish: done, total.
  std::function<void(int, int)> on_progress;
};

struct EvaluationResult {
  std::vector<EpisodeMetrics> episodes;  // in episode order
  std::vector<MissionBound> bounds;      // each episode's mission-length lower bound
  std::vector<Trajectory> trajectories;
  bool interrupted = false;
  double wall_s = 0.0;
};

EvaluationResult evaluate(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
                          const PolicyFactory& make_policy, const EvaluationOptions& options);

}  // namespace uavmarl
