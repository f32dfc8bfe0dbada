#include "cli/registry_setup.h"

#include "algorithms/register_builtin.h"
#include "cli/options.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/nn/precision.h"
#include "core/sweep/sweep_keys.h"
#include "core/train/train_keys.h"
#include "plugins/plugin_loader.h"

namespace uavmarl::cli {

Registry& registry_for(const Args& args) {
  static Registry registry;  // one per process: plug-ins stay loaded
  static bool loaded = false;
  if (!loaded) {
    loaded = true;
    register_builtin_algorithms(registry);
    load_plugins_from(registry, default_plugin_directory());
    for (const std::string& path : plugin_paths(args)) load_plugin(registry, path);
  }
  return registry;
}

config::Schema run_schema(const Registry& registry) {
  config::Schema schema;
  config::declare_run_keys(schema);
  declare_train_keys(schema);
  declare_env_keys(schema);
  nn::declare_nn_keys(schema);
  for (const AlgorithmEntry* entry : registry.algorithms()) {
    if (entry->declare_keys) entry->declare_keys(schema);
  }
  // Last, so their [sweep] section follows the keys they sweep; an experiment file that
  // describes a sweep then also reads in train and eval.
  sweep::declare_sweep_keys(schema);
  return schema;
}

SwitchOption overwrite_switch() {
  return {"overwrite", "replace an existing result file (only once the new one is complete)"};
}

}  // namespace uavmarl::cli
