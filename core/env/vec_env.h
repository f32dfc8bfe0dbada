// The batch runner: E environments stepped together on the TBB pool, as the training
// samplers, `bench env` and the Python module (plugins/python/batch_env.h) use them: actions
// in, observations written straight into one preallocated (envs x fleet) x observation_size
// row-major batch, finished episodes reset in place (or, without auto-reset, left ended until
// reset_env). Episodes are numbered and seeded by the one rule of core/env/episode_seeds.h:
// per environment for training (environment k's j-th episode is derive_seed(seed, k, j)),
// or as `uavmarl eval` numbers them (environment k plays evaluation episodes k, k + E, ...).
// Results are the same whatever the thread count or the order in which TBB runs the
// environments.
// Optionally (a centralised critic, MAPPO) it also writes every agent's centralised input,
// its own observation followed by the global state relative to it (global_state.h).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/env/env.h"
#include "core/env/episode_seeds.h"

namespace uavmarl {

struct VecEnvOptions {
  int num_envs = 1;
  uint64_t seed = 0;
  EpisodeNumbering numbering = EpisodeNumbering::kPerEnvironment;
  bool auto_reset = true;
};

// Sees each environment as its episode starts and after each of its steps, before a
// finished episode is reset (what reads an episode's last state: Python's mission bounds).
// Called from the pool's threads, concurrently for different environments.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void episode_started(int k, const Env& env) = 0;
  virtual void stepped(int k, const Env& env) = 0;
};

class VecEnv {
 public:
  VecEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
         const VecEnvOptions& options);
  VecEnv(const EnvConfig& config, std::shared_ptr<const Scenario> scenario, int num_envs,
         uint64_t seed)
      : VecEnv(config, std::move(scenario), VecEnvOptions{num_envs, seed}) {}

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int fleet_size() const { return fleet_size_; }
  int observation_size() const { return obs_size_; }
  int agents() const { return num_envs() * fleet_size_; }
  EpisodeNumbering numbering() const { return numbering_; }
  bool auto_reset() const { return auto_reset_; }

  // Starts every environment's first episode (under SEED, when given) and writes its
  // observations.
  void reset();
  void reset(uint64_t seed);
  // Environment k starts episode number EPISODE of its numbering now (for evaluation
  // numbering, its later auto-resets continue with EPISODE + E, EPISODE + 2E, ...); its
  // rewards and flags are cleared. Throws std::out_of_range for another K.
  void reset_env(int k, uint64_t episode);
  // One step of every environment (actions: agents() values, environment-major).
  // A finished environment keeps its last observation in final_observations() and, with
  // auto-reset, starts its next episode, whose first observation lands in observations();
  // without, it must be reset_env'd before the next step (std::logic_error, thrown before
  // anything is stepped).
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
  // Metrics and number of the episode environment k finished in the last step (valid when
  // done).
  const EpisodeMetrics& finished_metrics(int k) const { return finished_[k]; }
  uint64_t finished_episode(int k) const { return finished_episode_[k]; }
  const Env& env(int k) const { return envs_[k]; }
  // Every environment's phase timer (Env::set_phase_timer); only for single-threaded
  // stepping, as the environments then share it.
  void set_phase_timer(StepPhaseTimer* timer) {
    for (Env& env : envs_) env.set_phase_timer(timer);
  }
  // OBSERVER (may be null; must outlive its use) sees every episode start and step from now.
  void set_observer(EpisodeObserver* observer) { observer_ = observer; }

  // The seed of environment k's episode number EPISODE, by this batch's numbering.
  uint64_t episode_seed(int k, uint64_t episode) const;
  uint64_t seed() const { return seed_; }
  // The episode number environment k is playing, its seed, and (per environment) all.
  uint64_t episode(int k) const { return episode_[k]; }
  std::span<const uint64_t> episodes() const { return episode_; }
  std::span<const uint64_t> episode_seeds() const { return episode_seed_; }
  // Episodes environment k has started since reset() (with per-environment numbering, the
  // number its next episode gets).
  uint64_t episodes_started(int k) const { return episodes_started_[k]; }
  // Counts every episode start of environment k, reset() and reset_env() included, and is
  // never cleared: what acts on the batch can tell that k began a new episode since it
  // last looked.
  uint64_t episode_serial(int k) const { return serial_[k]; }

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
  void start_episode(int k, uint64_t episode);
  void step_one(int k, std::span<const int8_t> actions);
  void write_observations(int k, std::vector<float>& into);
  // Environment k's agents' centralised inputs from its current state and observations,
  // or (FINAL_STATE) into final_centralised_inputs() from its final observations.
  void write_centralised(int k, bool final_state);

  int fleet_size_ = 0;
  int obs_size_ = 0;
  uint64_t seed_ = 0;
  EpisodeNumbering numbering_ = EpisodeNumbering::kPerEnvironment;
  bool auto_reset_ = true;
  EpisodeObserver* observer_ = nullptr;
  std::vector<Env> envs_;
  std::vector<uint64_t> episodes_started_;
  std::vector<uint64_t> episode_;
  std::vector<uint64_t> episode_seed_;
  std::vector<uint64_t> serial_;
  std::vector<uint64_t> finished_episode_;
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
