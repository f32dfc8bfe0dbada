// The [sweep] keys: the axes of `uavmarl sweep` (cli/README.md), declared in the schema like every
// other key, so one experiment file can describe a whole sweep:
//   [sweep]
//   algo = ppo,greedy            # registered algorithms and heuristic policies
//   fleet = 4,8,12,16            # fleet.size values
//   arrival_rate = 0.1,0.2       # tasks.arrival_rate values
//   seeds = 0-2                  # run.seed values: a list, a range, or both (0-2,7)
//   axis = ppo.lr=1e-3,3e-4 train.workers=2,4   # any other keys, separated by spaces
// An empty list (the default) means the one value of the underlying key. Every command
// declares these keys, so `train --config sweep.ini` reads the same file (and ignores
// them); in `sweep` the short options --algo, --fleet and --arrival-rate name these lists
// instead of the single values that train and eval give them.
//
// They live here, with the schema every command shares (core/run/run_schema.h), and not in
// core/sweep, which runs sweeps on top of run: the schema below must not reach up to it.
#pragma once

#include <string_view>

#include "core/config/schema.h"

namespace uavmarl::sweep {

inline constexpr std::string_view kAlgoKey = "sweep.algo";
inline constexpr std::string_view kFleetKey = "sweep.fleet";
inline constexpr std::string_view kArrivalKey = "sweep.arrival_rate";
inline constexpr std::string_view kSeedsKey = "sweep.seeds";
inline constexpr std::string_view kAxisKey = "sweep.axis";

// Declares sweep.algo, sweep.fleet, sweep.arrival_rate, sweep.seeds and sweep.axis,
// without short aliases.
void declare_sweep_keys(config::Schema& schema);

bool is_sweep_key(std::string_view name);

}  // namespace uavmarl::sweep
