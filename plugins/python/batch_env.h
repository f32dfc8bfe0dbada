// E environments stepped together for the Python module (plugins/python/README.md): the
// EnvPool-style batch behind uavmarl.VecEnv, and with one environment and no auto-reset the
// PettingZoo-style uavmarl.ParallelEnv. Every output is a preallocated buffer that Python
// reads through numpy views without a copy: observations [E, N, D], rewards [E, N],
// terminated and truncated [E]; step() writes them in place and allocates nothing.
//
// The batch is the one batch runner, core/env/vec_env.h, with evaluation numbering
// (core/env/episode_seeds.h): with base seed S, environment k plays evaluation episodes
// k, k + E, k + 2E, ..., so a batch with seed S plays the episodes of `uavmarl eval --seed S`,
// whatever the thread count. What this class adds for Python: its own pool of `threads`, the
// action buffer Python fills, the mission-length bounds of every episode, and the guard of
// one caller at a time. Auto-reset: an environment whose episode ends in a step sets
// terminated or truncated, keeps the step's rewards, copies its last observation to
// final_observations and starts its next episode, whose first observation is in
// observations on return.
#pragma once

#include "plugins/python/one_caller.h"

#include <tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env.h"
#include "core/env/vec_env.h"
#include "core/eval/mission_bound.h"

namespace uavmarl::python {

struct BatchOptions {
  int num_envs = 1;
  uint64_t seed = 0;
  int threads = 1;  // 0: all cores; 1 steps on the calling thread
  bool auto_reset = true;
};

class BatchEnv : private EpisodeObserver {
 public:
  // Throws UsageError for num_envs < 1 or threads < 0.
  BatchEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
           const BatchOptions& options);
  // The runner holds a pointer to this batch (its episode observer): never copied or moved.
  BatchEnv(const BatchEnv&) = delete;
  BatchEnv& operator=(const BatchEnv&) = delete;

  int num_envs() const { return vec_.num_envs(); }
  int fleet_size() const { return vec_.fleet_size(); }
  int observation_size() const { return vec_.observation_size(); }
  int agents() const { return vec_.agents(); }
  int threads() const { return threads_; }
  bool auto_reset() const { return vec_.auto_reset(); }
  uint64_t seed() const { return vec_.seed(); }
  const EnvConfig& config() const { return vec_.env(0).config(); }
  const std::shared_ptr<const Scenario>& scenario() const { return scenario_; }
  const Env& env(int k) const { return vec_.env(k); }
  // Distinct for every BatchEnv of the process, so a policy knows which batch it acts on.
  uint64_t id() const { return id_; }

  // Every environment starts its first episode under base seed SEED (episode k).
  void reset(uint64_t seed);
  // Environment k starts evaluation episode EPISODE of the current base seed; its later
  // auto-resets continue with EPISODE + E, EPISODE + 2 E, ... Throws std::out_of_range for
  // another K, std::invalid_argument for an EPISODE past 2^31 - 1 (`uavmarl eval` numbers
  // its episodes by int).
  void reset_env(int k, uint64_t episode);

  // The actions of the next step, environment-major (agents() values); fill, then step().
  std::span<int8_t> action_buffer() { return actions_; }
  // One step of every environment with action_buffer(). Without auto-reset an
  // environment whose episode has ended must be reset first (std::logic_error).
  void step();

  std::span<const float> observations() const { return vec_.observations(); }
  std::span<const float> final_observations() const { return vec_.final_observations(); }
  std::span<const float> rewards() const { return vec_.rewards(); }
  std::span<const uint8_t> terminated() const { return vec_.terminated(); }
  std::span<const uint8_t> truncated() const { return vec_.truncated(); }

  // The evaluation episode environment k is playing, and its seed.
  uint64_t episode(int k) const { return vec_.episode(k); }
  uint64_t episode_seed(int k) const { return vec_.episode_seeds()[k]; }
  std::span<const uint64_t> episodes() const { return vec_.episodes(); }
  std::span<const uint64_t> episode_seeds() const { return vec_.episode_seeds(); }
  // Counts calls to reset(), reset_env() and episode starts, so a policy acting on this
  // batch can tell that environment k began a new episode since it last looked.
  uint64_t episode_serial(int k) const { return vec_.episode_serial(k); }
  // The episode environment k ended in the last step (valid when it ended): its metrics
  // and evaluation episode index.
  const EpisodeMetrics& finished_metrics(int k) const { return vec_.finished_metrics(k); }
  // The mission-length lower bound (core/eval/mission_bound.h) of that finished episode, and
  // of environment k's running one from the tasks it has created so far.
  const MissionBound& finished_bound(int k) const { return finished_bounds_[k]; }
  MissionBound bound(int k) const { return bounds_[k].bound(); }
  uint64_t finished_episode(int k) const { return vec_.finished_episode(k); }

  // Held by every Python call that steps, acts or resets (one_caller.h).
  InUse in_use;

 private:
  // EpisodeObserver: the bounds follow every episode's tasks, its last step's included.
  void episode_started(int k, const Env& env) override { bounds_[k].begin(env); }
  void stepped(int k, const Env& env) override {
    bounds_[k].observe(env);
    if (env.done()) finished_bounds_[k] = bounds_[k].bound();
  }

  std::shared_ptr<const Scenario> scenario_;
  uint64_t id_ = 0;
  int threads_ = 1;
  std::vector<MissionBoundTracker> bounds_;
  std::vector<MissionBound> finished_bounds_;
  VecEnv vec_;                              // after the bounds: its reset reports to them
  std::unique_ptr<tbb::task_arena> arena_;  // threads_ slots; one runs on the calling thread
  std::vector<int8_t> actions_;
};

}  // namespace uavmarl::python
