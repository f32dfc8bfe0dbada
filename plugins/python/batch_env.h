// E environments stepped together for the Python module (plugins/python/README.md): the
// EnvPool-style batch behind uavmarl.VecEnv, and with one environment and no auto-reset the
// PettingZoo-style uavmarl.ParallelEnv. Every output is a preallocated buffer that Python
// reads through numpy views without a copy: observations [E, N, D], rewards [E, N],
// terminated and truncated [E]; step() writes them in place and allocates nothing.
//
// Seeds follow `uavmarl eval` (core/eval/evaluator.h): with base seed S, environment k's
// j-th episode is evaluation episode k + j * E, seeded evaluation_episode_seed(S, k + j E),
// so a batch with seed S plays the episodes of `uavmarl eval --seed S`, whatever the thread
// count. Auto-reset: an environment whose episode ends in a step sets terminated or
// truncated, keeps the step's rewards, copies its last observation to final_observations
// and starts its next episode, whose first observation is in observations on return.
#pragma once

#include "plugins/python/one_caller.h"

#include <tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env.h"
#include "core/eval/mission_bound.h"

namespace uavmarl::python {

struct BatchOptions {
  int num_envs = 1;
  uint64_t seed = 0;
  int threads = 1;  // 0: all cores; 1 steps on the calling thread
  bool auto_reset = true;
};

class BatchEnv {
 public:
  // Throws UsageError for num_envs < 1 or threads < 0.
  BatchEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
           const BatchOptions& options);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int fleet_size() const { return fleet_size_; }
  int observation_size() const { return obs_size_; }
  int agents() const { return num_envs() * fleet_size_; }
  int threads() const { return threads_; }
  bool auto_reset() const { return auto_reset_; }
  uint64_t seed() const { return seed_; }
  const EnvConfig& config() const { return envs_.front().config(); }
  const std::shared_ptr<const Scenario>& scenario() const { return scenario_; }
  const Env& env(int k) const { return envs_[k]; }
  // Distinct for every BatchEnv of the process, so a policy knows which batch it acts on.
  uint64_t id() const { return id_; }

  // Every environment starts its first episode under base seed SEED (episode k).
  void reset(uint64_t seed);
  // Environment k starts evaluation episode EPISODE of the current base seed; its later
  // auto-resets continue with EPISODE + E, EPISODE + 2 E, ... Throws std::out_of_range for
  // another K, std::invalid_argument for an EPISODE past 2^31 - 1 (seeds number episodes by
  // int).
  void reset_env(int k, uint64_t episode);

  // The actions of the next step, environment-major (agents() values); fill, then step().
  std::span<int8_t> action_buffer() { return actions_; }
  // One step of every environment with action_buffer(). Without auto-reset an
  // environment whose episode has ended must be reset first (std::logic_error).
  void step();

  std::span<float> observations() { return observations_; }
  std::span<const float> observations() const { return observations_; }
  std::span<float> final_observations() { return final_observations_; }
  std::span<float> rewards() { return rewards_; }
  std::span<uint8_t> terminated() { return terminated_; }
  std::span<uint8_t> truncated() { return truncated_; }

  // The evaluation episode environment k is playing, and its seed.
  uint64_t episode(int k) const { return episode_[k]; }
  uint64_t episode_seed(int k) const { return episode_seed_[k]; }
  std::span<const uint64_t> episodes() const { return episode_; }
  std::span<const uint64_t> episode_seeds() const { return episode_seed_; }
  // Counts calls to reset(), reset_env() and episode starts, so a policy acting on this
  // batch can tell that environment k began a new episode since it last looked.
  uint64_t episode_serial(int k) const { return serial_[k]; }
  // The episode environment k ended in the last step (valid when it ended): its metrics
  // and evaluation episode index.
  const EpisodeMetrics& finished_metrics(int k) const { return finished_[k]; }
  // The mission-length lower bound (core/eval/mission_bound.h) of that finished episode, and
  // of environment k's running one from the tasks it has created so far.
  const MissionBound& finished_bound(int k) const { return finished_bounds_[k]; }
  MissionBound bound(int k) const { return bounds_[k].bound(); }
  uint64_t finished_episode(int k) const { return finished_episode_[k]; }

  // Held by every Python call that steps, acts or resets (one_caller.h).
  InUse in_use;

 private:
  void start_episode(int k, uint64_t episode);
  void step_one(int k);
  size_t obs_offset(int k) const { return static_cast<size_t>(k) * fleet_size_ * obs_size_; }
  std::span<float> obs_block(std::vector<float>& buffer, int k) {
    return {buffer.data() + obs_offset(k), static_cast<size_t>(fleet_size_) * obs_size_};
  }

  std::shared_ptr<const Scenario> scenario_;
  uint64_t id_ = 0;
  int fleet_size_ = 0;
  int obs_size_ = 0;
  int threads_ = 1;
  bool auto_reset_ = true;
  uint64_t seed_ = 0;
  std::vector<Env> envs_;
  std::unique_ptr<tbb::task_arena> arena_;  // only with threads > 1
  std::vector<int8_t> actions_;
  std::vector<float> observations_;
  std::vector<float> final_observations_;
  std::vector<float> rewards_;
  std::vector<uint8_t> terminated_;
  std::vector<uint8_t> truncated_;
  std::vector<uint64_t> episode_;
  std::vector<uint64_t> episode_seed_;
  std::vector<uint64_t> serial_;
  std::vector<EpisodeMetrics> finished_;
  std::vector<MissionBoundTracker> bounds_;
  std::vector<MissionBound> finished_bounds_;
  std::vector<uint64_t> finished_episode_;
};

}  // namespace uavmarl::python
