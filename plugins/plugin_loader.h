// Loads plug-ins with dlopen and calls their entry point (plugin_api.h). Libraries stay
// loaded for the life of the process: registered factories point into them.
#pragma once

#include <string>

#include "core/registry.h"

namespace uavmarl {

// Throws UsageError naming the path and what went wrong (not found, not a shared
// library, no entry point, API version mismatch, duplicate names).
void load_plugin(Registry& registry, const std::string& path);

// Loads every libuavmarl_*.so in `directory` (sorted by name); a missing directory
// loads nothing.
void load_plugins_from(Registry& registry, const std::string& directory);

// Where the default plug-ins (random, greedy) live: <executable dir>/plugins, else
// <executable dir>/../lib/uavmarl/plugins.
std::string default_plugin_directory();

}  // namespace uavmarl
