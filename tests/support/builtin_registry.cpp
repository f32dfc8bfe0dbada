#include "tests/support/builtin_registry.h"

#include "algorithms/register_builtin.h"
#include "plugins/plugin_loader.h"

namespace uavmarl::test {

const Registry& builtin_registry() {
  static const Registry* registry = [] {
    auto* built = new Registry;  // never destroyed: plug-ins stay loaded to the end
    register_builtin_algorithms(*built);
    load_plugins_from(*built, UAVMARL_PLUGIN_DIR);
    return built;
  }();
  return *registry;
}

}  // namespace uavmarl::test
