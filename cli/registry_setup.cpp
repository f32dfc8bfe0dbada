#include "cli/registry_setup.h"

#include <filesystem>

#include "algorithms/register_builtin.h"
#include "plugins/plugin_loader.h"

namespace uavmarl::cli {

namespace {

// Whether the plug-in at PATH is loaded already (under this or another spelling of its path).
bool is_loaded(const Registry& registry, const std::string& path) {
  std::error_code ignored;
  const auto wanted = std::filesystem::weakly_canonical(path, ignored);
  for (const std::string& loaded : registry.plugins()) {
    if (std::filesystem::weakly_canonical(loaded, ignored) == wanted) return true;
  }
  return false;
}

}  // namespace

Registry& registry_for(const Args& args) {
  static Registry registry;  // one per process: plug-ins stay loaded
  static bool initialised = false;
  if (!initialised) {
    initialised = true;
    register_builtin_algorithms(registry);
    load_plugins_from(registry, default_plugin_directory());
  }
  // Every call's --plugin paths are loaded, each once, so a later call in the same process
  // (the Python module, tests) gets the plug-ins it names too.
  for (const std::string& path : plugin_paths(args)) {
    if (!is_loaded(registry, path)) load_plugin(registry, path);
  }
  return registry;
}

SwitchOption overwrite_switch() {
  return {"overwrite", "replace an existing result file (only once the new one is complete)"};
}

}  // namespace uavmarl::cli
