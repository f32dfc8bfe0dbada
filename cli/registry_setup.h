// The registry a command works with (the built-in algorithms, the default plug-ins from
// beside the executable, then every --plugin PATH of the command line), and the schema of
// the commands that run episodes.
#pragma once

#include "cli/commands.h"
#include "cli/options.h"
#include "core/config/schema.h"
#include "core/registry.h"
#include "core/run/run_schema.h"

namespace uavmarl::cli {

Registry& registry_for(const Args& args);

// The schema of the commands that run episodes (core/run/run_schema.h).
using uavmarl::run_schema;

// --overwrite, as train and eval offer it.
SwitchOption overwrite_switch();

}  // namespace uavmarl::cli
