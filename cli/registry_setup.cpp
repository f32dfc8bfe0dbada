#include "cli/registry_setup.h"

#include "algorithms/register_builtin.h"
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

SwitchOption overwrite_switch() {
  return {"overwrite", "replace an existing result file (only once the new one is complete)"};
}

}  // namespace uavmarl::cli
