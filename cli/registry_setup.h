// The registry a command works with: the default plug-ins (random, greedy) from beside
// the executable, then every --plugin PATH of the command line.
#pragma once

#include "cli/commands.h"
#include "core/registry.h"

namespace uavmarl::cli {

Registry& registry_for(const Args& args);

}  // namespace uavmarl::cli
