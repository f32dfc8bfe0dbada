#include "tests/support/builtin_registry.h"

#include <cstdlib>
#include <sstream>
#include <string>

#include "algorithms/register_builtin.h"
#include "plugins/plugin_loader.h"

namespace uavmarl::test {

const Registry& builtin_registry() {
  static const Registry* registry = [] {
    auto* built = new Registry;  // never destroyed: plug-ins stay loaded to the end
    register_builtin_algorithms(*built);
    load_plugins_from(*built, UAVMARL_PLUGIN_DIR);
    // Plug-ins built elsewhere, checked by the same suites (the registry's conformance
    // suite among them): UAVMARL_TEST_PLUGINS=path[:path...], as the out-of-tree plug-in
    // test (tests/plugins/out_of_tree_test.py) runs it.
    if (const char* extra = std::getenv("UAVMARL_TEST_PLUGINS")) {
      std::istringstream paths(extra);
      for (std::string path; std::getline(paths, path, ':');) {
        if (!path.empty()) load_plugin(*built, path);
      }
    }
    return built;
  }();
  return *registry;
}

}  // namespace uavmarl::test
