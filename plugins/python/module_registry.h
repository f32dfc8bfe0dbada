// The registry the Python module acts with, as the CLI's (cli/registry_setup.h): the
// built-in algorithms, the default plug-ins (random, greedy) from the build's plugins/
// folder, which uavmarl/__init__.py names at import since /proc/self/exe is the Python
// interpreter here, and any plug-in the user loads with uavmarl.load_plugin.
#pragma once

#include <string>

#include "core/registry.h"

namespace uavmarl::python {

// The process's registry; the built-in algorithms are registered on first use.
Registry& module_registry();

// Loads every libuavmarl_*.so of DIRECTORY once (a second call with it does nothing);
// throws UsageError as `uavmarl --plugin` does.
void load_plugin_directory(const std::string& directory);

}  // namespace uavmarl::python
