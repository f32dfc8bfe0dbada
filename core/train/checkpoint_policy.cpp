#include "core/train/checkpoint_policy.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string_view>

#include "core/config/ini_source.h"
#include "core/config/key_differences.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"

namespace uavmarl {
namespace {

// The keys that decide what each float of an observation means. A policy evaluated with
// other values would read inputs of another meaning, even where their count happens to
// fit its network (obs.offsets changes no size at all), so they must match.
constexpr const char* kObservationKeys[] = {
    "fleet.size", "obs.pending_tasks", "obs.mission_progress", "obs.depot_flag", "obs.offsets"};

void check_observation_keys(const std::string& path, const config::Config& stored,
                            const EnvConfig& env) {
  config::Config current(stored.schema());
  set_env_keys(current, env);
  const auto differences = config::key_differences(stored, current, [](std::string_view key) {
    return std::find(std::begin(kObservationKeys), std::end(kObservationKeys), key) ==
           std::end(kObservationKeys);
  });
  if (differences.empty()) return;
  std::string trained, fix;
  for (const config::KeyDifference& d : differences) {
    trained +=
        (trained.empty() ? "" : ", ") + d.key + " = " + d.stored + " (here: " + d.wanted + ")";
    fix += " --" + d.key + " " + d.stored;
  }
  throw UsageError("--checkpoint: '" + path + "' was trained with " + trained +
                   ", which set what its observations mean; evaluate it with the same:" + fix);
}

// A trained policy and the checkpoint whose weights it reads, released in that order.
class CheckpointPolicy final : public Policy {
 public:
  CheckpointPolicy(std::shared_ptr<const LoadedCheckpoint> checkpoint, bool stochastic)
      : checkpoint_(std::move(checkpoint)),
        policy_(checkpoint_->trained->make_policy(stochastic)) {}
  void begin_episode(const Env& env, uint64_t episode_seed) override {
    policy_->begin_episode(env, episode_seed);
  }
  void act(const Env& env, std::span<const float> observations,
           std::span<int8_t> actions) override {
    policy_->act(env, observations, actions);
  }

 private:
  std::shared_ptr<const LoadedCheckpoint> checkpoint_;  // declared first: outlives policy_
  std::unique_ptr<Policy> policy_;
};

}  // namespace

PolicyFactory checkpoint_policy_factory(std::shared_ptr<const LoadedCheckpoint> checkpoint) {
  return [checkpoint = std::move(checkpoint)](const PolicyContext& context) {
    return std::make_unique<CheckpointPolicy>(checkpoint, context.stochastic);
  };
}

LoadedCheckpoint load_checkpoint(const std::string& path, const Registry& registry,
                                 const config::Schema& schema, const EnvConfig& env,
                                 std::shared_ptr<const Scenario> scenario,
                                 const std::string& precision) {
  if (!std::filesystem::is_regular_file(path)) {
    throw UsageError("--checkpoint: '" + path + "' is not a file");
  }
  h5::File file = [&] {
    try {
      return h5::File::open_read_only(path);
    } catch (const RunError& e) {
      throw UsageError("--checkpoint: '" + path + "' is not a readable HDF5 file (" + e.what() +
                       ")");
    }
  }();
  if (!h5::exists(file, "train/checkpoint") || !h5::has_attr(file, "config") ||
      !h5::has_attr(file, "algorithm")) {
    throw UsageError("--checkpoint: '" + path +
                     "' holds no /train/checkpoint; pass a file written by uavmarl train");
  }
  config::Config stored(schema);
  config::apply_ini_text(stored, h5::read_string_attr(file, "config"), path + ":config");
  if (!precision.empty() && schema.contains("nn.precision")) {
    stored.set("nn.precision", precision, "the evaluating command");
  }
  check_observation_keys(path, stored, env);
  LoadedCheckpoint loaded;
  loaded.algorithm = h5::read_string_attr(file, "algorithm");
  const AlgorithmEntry& entry = registry.algorithm(loaded.algorithm);
  loaded.trained = entry.make(TrainContext{stored, env, std::move(scenario), 0});
  try {
    loaded.trained->load(h5::open_group(file, "train/checkpoint"));
  } catch (const UsageError& e) {
    throw UsageError("--checkpoint: '" + path + "' does not fit this configuration (" +
                     std::to_string(env.fleet_size) + " UAVs, observations of " +
                     std::to_string(Env::observation_size(env)) + " values): " + e.what());
  } catch (const RunError& e) {
    throw UsageError("--checkpoint: '" + path + "' is damaged or incomplete: " + e.what());
  }
  return loaded;
}

}  // namespace uavmarl
