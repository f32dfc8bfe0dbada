#include "plugins/python/module_registry.h"

#include <set>

#include "algorithms/register_builtin.h"
#include "plugins/plugin_loader.h"

namespace uavmarl::python {

Registry& module_registry() {
  static Registry registry = [] {
    Registry built;
    register_builtin_algorithms(built);
    return built;
  }();
  return registry;
}

void load_plugin_directory(const std::string& directory) {
  static std::set<std::string> loaded;
  if (!loaded.insert(directory).second) return;
  load_plugins_from(module_registry(), directory);
}

}  // namespace uavmarl::python
