#include "plugins/python/batch_policy.h"

#include <filesystem>
#include <string>

#include "core/config/ini_source.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/nn/precision.h"

namespace uavmarl::python {

std::unique_ptr<BatchPolicy> BatchPolicy::from_checkpoint(const std::string& path,
                                                          const Registry& registry,
                                                          const config::Config& config) {
  std::unique_ptr<BatchPolicy> policy(new BatchPolicy());
  const EnvConfig env = env_config_from(config);
  auto scenario = Scenario::load(env);
  const std::string precision =
      config.schema().contains("nn.precision") ? config.get_text("nn.precision") : "";
  policy->trained_ = load_checkpoint(path, registry, config.schema(), env, scenario, precision);
  policy->name_ = policy->trained_.algorithm;
  const Algorithm* trained = policy->trained_.trained.get();
  policy->make_ = [trained](const PolicyContext& context) {
    return trained->make_policy(context.stochastic);
  };
  policy->bind(env, std::move(scenario));
  return policy;
}

std::unique_ptr<BatchPolicy> BatchPolicy::heuristic(const std::string& name,
                                                    const Registry& registry) {
  const PolicyEntry& entry = registry.policy(name);
  std::unique_ptr<BatchPolicy> policy(new BatchPolicy());
  policy->name_ = entry.name;
  policy->make_ = entry.make;
  return policy;
}

void BatchPolicy::bind(const EnvConfig& env, std::shared_ptr<const Scenario> scenario) {
  env_ = env;
  scenario_ = std::move(scenario);
  probe_ = std::make_unique<Env>(env_, scenario_);
  probe_->reset(0);
}

void BatchPolicy::check_fits(int fleet_size, int observation_size) const {
  if (fleet_size == env_.fleet_size && observation_size == Env::observation_size(env_)) return;
  throw UsageError("policy " + name_ + " was built for " + std::to_string(env_.fleet_size) +
                   " UAVs and observations of " + std::to_string(Env::observation_size(env_)) +
                   " values; got " + std::to_string(fleet_size) + " UAVs and " +
                   std::to_string(observation_size) + " values");
}

Policy& BatchPolicy::instance(Rows& rows, int row, const PolicyContext& context) {
  while (static_cast<int>(rows.instances.size()) <= row) {
    rows.instances.push_back(make_(context));
    rows.serial.push_back(0);
  }
  return *rows.instances[row];
}

BatchPolicy::Bound& BatchPolicy::bound_to(const std::shared_ptr<const BatchEnv>& batch) {
  const auto found = bound_.find(batch->id());
  if (found != bound_.end()) return found->second;
  if (!reads_state()) check_fits(batch->fleet_size(), batch->observation_size());
  std::erase_if(bound_, [](const auto& entry) { return entry.second.batch.expired(); });
  Bound& bound = bound_[batch->id()];
  bound.batch = batch;
  // A heuristic plays the world of the batch it acts on; a checkpoint its own network's.
  bound.env = reads_state() ? batch->config() : env_;
  bound.scenario = reads_state() ? batch->scenario() : scenario_;
  return bound;
}

std::span<const int8_t> BatchPolicy::act_env(const std::shared_ptr<const BatchEnv>& batch,
                                             bool stochastic) {
  Bound& bound = bound_to(batch);
  actions_.resize(batch->agents());
  Rows& rows = bound.rows[stochastic ? 1 : 0];
  const PolicyContext context{bound.env, *bound.scenario, stochastic};
  const std::span<const float> observations = batch->observations();
  const size_t fleet = batch->fleet_size();
  const size_t block = fleet * batch->observation_size();
  for (int k = 0; k < batch->num_envs(); ++k) {
    Policy& policy = instance(rows, k, context);
    if (rows.serial[k] != batch->episode_serial(k)) {
      policy.begin_episode(batch->env(k), batch->episode_seed(k));
      rows.serial[k] = batch->episode_serial(k);
    }
    policy.act(batch->env(k), observations.subspan(k * block, block),
               std::span<int8_t>(actions_).subspan(k * fleet, fleet));
  }
  return actions_;
}

void BatchPolicy::act_observations(const float* observations, int rows_count, int fleet,
                                   int observation_size, int8_t* actions, bool stochastic) {
  if (reads_state()) {
    throw UsageError("policy " + name_ +
                     " reads the environment's state, not observations alone; use "
                     "act_env(env) with a uavmarl.ParallelEnv or uavmarl.VecEnv");
  }
  check_fits(fleet, observation_size);
  const size_t block = static_cast<size_t>(fleet) * observation_size;
  Rows& rows = obs_rows_[stochastic ? 1 : 0];
  const PolicyContext context{env_, *scenario_, stochastic};
  for (int r = 0; r < rows_count; ++r) {
    Policy& policy = instance(rows, r, context);
    if (rows.serial[r] == 0) {
      policy.begin_episode(*probe_, derive_seed(seed_, static_cast<uint64_t>(r)));
      rows.serial[r] = 1;
    }
    policy.act(*probe_, {observations + r * block, block},
               {actions + static_cast<size_t>(r) * fleet, static_cast<size_t>(fleet)});
  }
}

void BatchPolicy::reset(uint64_t seed) {
  seed_ = seed;
  bound_.clear();
  for (Rows& rows : obs_rows_) rows.serial.assign(rows.serial.size(), 0);
}

}  // namespace uavmarl::python
