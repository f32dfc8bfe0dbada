// A batch of environments stepped together on the TBB pool, the way samplers and
// evaluators use them: actions in, observations written straight into one preallocated
// (envs x fleet) x observation_size row-major batch, finished episodes reset in place.
// Environment k's e-th episode is seeded derive_seed(seed, k, e), so results are the
// same whatever the thread count or the order in which TBB runs the environments.
// Optionally (a centralised critic, MAPPO) it also writes every agent's centralised input,
// its own observation followed by the global state relative to it (global_state.h).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {

class VecEnv {
 public:
  VecEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario, int num_envs,
         uint64_t seed);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int fleet_size() const { return fleet_size_; }
  int observation_size() const { return obs_size_; }
  int agents() const { return num_envs() * fleet_size_; }

  // Starts every environment's first episode and writes its observations.
  void reset();
  // One step of every environment (actions: agents() values, environment-major).
  // A finished environment keeps its last observation in final_observations() and
  // starts its next episode, whose first observation lands in observations().
  void step(std::span<const int8_t> actions);

  std::span<float> observations() { return observations_; }
  std::span<const float> observations() const { return observations_; }
  std::span<const float> final_observations() const { return final_observations_; }
  std::span<const float> rewards() const { return rewards_; }

  // Centralised inputs, off until enabled: from then on reset(), step() and
  // import_env_state() also write, per agent, [observation ; global state relative to it]
  // (centralised_input_size() = observation_size() + global_state_size floats) into one
  // row-major agents x centralised_input_size() batch, and a finished environment's last
  // ones into final_centralised_inputs(). Empty while off.
  void enable_centralised_inputs();
  int centralised_input_size() const { return central_size_; }
  std::span<const float> centralised_inputs() const { return central_; }
  std::span<const float> final_centralised_inputs() const { return final_central_; }
  // Per environment, for the step just taken.
  std::span<const uint8_t> terminated() const { return terminated_; }
  std::span<const uint8_t> truncated() const { return truncated_; }
  // Metrics of the episode environment k finished in the last step (valid when done).
  const EpisodeMetrics& finished_metrics(int k) const { return finished_[k]; }
  const Env& env(int k) const { return envs_[k]; }
  // Every environment's phase timer (Env::set_phase_timer); only for single-threaded
  // stepping, as the environments then share it.
  void set_phase_timer(StepPhaseTimer* timer) {
    for (Env& env : envs_) env.set_phase_timer(timer);
  }
  uint64_t episode_seed(int k, uint64_t episode) const { return derive_seed(seed_, k, episode); }
  uint64_t seed() const { return seed_; }
  // Episodes environment k has started (its next episode is seeded with this index).
  uint64_t episodes_started(int k) const { return episodes_started_[k]; }

  // Checkpoints (vec_env_state.h): restores environment k mid-episode and its episode
  // counter, and rewrites its observations, so the next step() continues as the saved
  // VecEnv would have. The last step's rewards, flags and final observations are not
  // state (every step rewrites them before they are read) and are zeroed. Throws
  // std::invalid_argument when STATE does not fit (Env::import_state) or its episode
  // has ended (a VecEnv resets finished environments within the step); check_env_state
  // throws the same without changing anything.
  void check_env_state(int k, const EnvState& state) const;
  void import_env_state(int k, const EnvState& state, uint64_t episodes_started);

 private:
  void step_one(int k, std::span<const int8_t> actions);
  // Environment k's agents' centralised inputs from its current state and observations,
  // or (FINAL_STATE) into final_centralised_inputs() from its final observations.
  void write_centralised(int k, bool final_state);

  int fleet_size_ = 0;
  int obs_size_ = 0;
  uint64_t seed_ = 0;
  std::vector<Env> envs_;
  std::vector<uint64_t> episodes_started_;
  std::vector<float> observations_;
  std::vector<float> final_observations_;
  std::vector<float> rewards_;
  std::vector<uint8_t> terminated_;
  std::vector<uint8_t> truncated_;
  std::vector<EpisodeMetrics> finished_;
  int central_size_ = 0;  // 0: centralised inputs off
  std::vector<float> central_;
  std::vector<float> final_central_;
};

}  // namespace uavmarl
