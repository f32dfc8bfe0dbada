// The registry a command works with (the built-in algorithms, the default plug-ins from
// beside the executable, then every --plugin PATH of the command line), and the schema of
// the commands that run episodes.
#pragma once

#include "cli/commands.h"
#include "cli/options.h"
#include "core/config/schema.h"
#include "core/registry.h"

namespace uavmarl::cli {

Registry& registry_for(const Args& args);

// run.*, eval.*, train.*, the environment's keys and every registered algorithm's keys:
// train and eval share them, since a checkpoint's stored configuration names them all.
config::Schema run_schema(const Registry& registry);

// --overwrite, as train and eval offer it.
SwitchOption overwrite_switch();

}  // namespace uavmarl::cli
