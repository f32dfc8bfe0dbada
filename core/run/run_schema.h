// The keys of every command that runs episodes: run.*, eval.*, train.*, the environment's,
// nn.*, every registered algorithm's and sweep.*. train and eval share them, since a
// checkpoint's stored configuration names them all; the command line (cli/) and the Python
// module (plugins/python/) both build their Config on this schema, so a key, its default
// and its error messages are the same wherever it is given.
#pragma once

#include "core/config/schema.h"
#include "core/registry.h"

namespace uavmarl {

config::Schema run_schema(const Registry& registry);

}  // namespace uavmarl
