#include "core/train/checkpoint_policy.h"

#include <filesystem>

#include "core/config/ini_source.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"

namespace uavmarl {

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
  LoadedCheckpoint loaded;
  loaded.algorithm = h5::read_string_attr(file, "algorithm");
  const AlgorithmEntry& entry = registry.algorithm(loaded.algorithm);
  loaded.trained = entry.make(TrainContext{stored, env, std::move(scenario), 0});
  try {
    loaded.trained->load(h5::open_group(file, "train/checkpoint"));
  } catch (const UsageError& e) {
    // Say what it was trained on: most often the fleet size (or an obs.* key) differs.
    const EnvConfig trained = env_config_from(stored);
    throw UsageError("--checkpoint: '" + path + "' does not fit this configuration (" +
                     std::to_string(env.fleet_size) + " UAVs, observations of " +
                     std::to_string(Env::observation_size(env)) + " values; it was trained with " +
                     std::to_string(trained.fleet_size) + " UAVs and observations of " +
                     std::to_string(Env::observation_size(trained)) +
                     " values: pass the environment keys it was trained with, e.g. --fleet " +
                     std::to_string(trained.fleet_size) + "): " + e.what());
  } catch (const RunError& e) {
    throw UsageError("--checkpoint: '" + path + "' is damaged or incomplete: " + e.what());
  }
  return loaded;
}

}  // namespace uavmarl
