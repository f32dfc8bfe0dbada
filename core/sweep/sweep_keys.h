// The schema of `uavmarl sweep` (cli/README.md): the [sweep] keys themselves are declared with
// every command's schema (core/run/sweep_section.h); here their short options are moved.
#pragma once

#include "core/config/schema.h"
#include "core/run/sweep_section.h"

namespace uavmarl::sweep {

// The schema of `uavmarl sweep`: RUN_SCHEMA (with the sweep keys, declared here if it lacks
// them) where --algo, --fleet and --arrival-rate alias the sweep lists rather than
// train.algo, fleet.size and tasks.arrival_rate, and --seeds aliases sweep.seeds.
config::Schema sweep_command_schema(const config::Schema& run_schema);

}  // namespace uavmarl::sweep
