// A registered policy acting for the Python module (uavmarl.Policy): the policy trained into
// a checkpoint file, loaded the way `uavmarl eval --checkpoint` loads it (core/train/
// checkpoint_policy.h), or a registered heuristic (greedy, random). One policy instance per
// environment row, so recurrent state (ppo-lstm) and per-episode RNGs never mix rows.
//
// act_env() acts on a BatchEnv from each environment's state and observations, starting a
// new episode on a row's instance whenever its environment began one (with that episode's
// seed): a policy stepping a batch of seed S plays exactly the episodes of
// `uavmarl eval --seed S`. act_observations() acts on observations alone, which only
// learned policies can do (heuristics read the environment's state).
#pragma once

#include "plugins/python/one_caller.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/registry.h"
#include "core/train/checkpoint_policy.h"
#include "plugins/python/batch_env.h"

namespace uavmarl::python {

class BatchPolicy {
 public:
  // The policy of a `uavmarl train` result file, for the environment of CONFIG (which must
  // hold the run schema's keys). Throws UsageError as `uavmarl eval --checkpoint` does.
  static std::unique_ptr<BatchPolicy> from_checkpoint(const std::string& path,
                                                      const Registry& registry,
                                                      const config::Config& config);
  // The registered policy NAME (UsageError naming the registered ones); it binds to the
  // configuration of the batch it acts on.
  static std::unique_ptr<BatchPolicy> heuristic(const std::string& name, const Registry& registry);

  const std::string& name() const { return name_; }
  bool reads_state() const { return !trained_.trained; }
  // The environment a checkpoint policy was built for (nullptr for heuristics).
  const EnvConfig* env_config() const { return trained_.trained ? &env_ : nullptr; }

  // Actions for every agent of BATCH (agents() values, environment-major), into a buffer
  // the policy owns until its next call. Each batch acted on has rows of its own, so one
  // policy may alternate between batches (training and evaluation environments, say);
  // the rows of batches that no longer exist are dropped when another one arrives.
  // Throws UsageError when BATCH's fleet or observation size differs from the checkpoint's.
  std::span<const int8_t> act_env(const std::shared_ptr<const BatchEnv>& batch, bool stochastic);
  // ROWS x FLEET x OBSERVATION_SIZE observations in (row-major), ROWS x FLEET actions out.
  // Row r's instance begins its episode on first use after construction or reset(), seeded
  // derive_seed(seed, r). Throws UsageError for a heuristic or sizes the checkpoint's
  // network does not take.
  void act_observations(const float* observations, int rows, int fleet, int observation_size,
                        int8_t* actions, bool stochastic);
  // Forgets every row's state: recurrent states, RNGs and which episode it was playing.
  void reset(uint64_t seed);

  // Held by every Python call that steps, acts or resets (one_caller.h).
  InUse in_use;

 private:
  struct Rows {
    std::vector<std::unique_ptr<Policy>> instances;
    std::vector<uint64_t> serial;  // the batch's episode_serial when the row began, or 0
  };
  // The rows acting on one batch, and the world a heuristic's instances were made for.
  struct Bound {
    std::weak_ptr<const BatchEnv> batch;
    EnvConfig env;
    std::shared_ptr<const Scenario> scenario;
    Rows rows[2];  // [stochastic]
  };
  BatchPolicy() = default;
  void bind(const EnvConfig& env, std::shared_ptr<const Scenario> scenario);
  Bound& bound_to(const std::shared_ptr<const BatchEnv>& batch);
  Policy& instance(Rows& rows, int row, const PolicyContext& context);
  void check_fits(int fleet_size, int observation_size) const;

  std::string name_;
  PolicyFactory make_;
  LoadedCheckpoint trained_;
  EnvConfig env_;
  std::shared_ptr<const Scenario> scenario_;
  std::unique_ptr<Env> probe_;  // sizes for policies acting on observations alone
  uint64_t seed_ = 0;
  std::map<uint64_t, Bound> bound_;  // act_env's rows, by BatchEnv::id()
  Rows obs_rows_[2];                 // act_observations' rows, [stochastic]
  std::vector<int8_t> actions_;
};

}  // namespace uavmarl::python
