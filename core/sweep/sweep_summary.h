// sweep.h5 (results/README.md): one row per cell of the sweep, rebuilt from whatever cell files
// exist, so it can be regenerated at any time (`uavmarl sweep --summarise`) and a shard
// that finishes sees every other shard's finished cells. The table /cells reads as
// pandas.DataFrame(f["cells"][:]):
//   index, key, status (done / resumable / todo), file, algorithm, kind (learning /
//   heuristic), fleet_size, arrival_rate, seed, one text column per extra axis (its key
//   with '_' for '.', e.g. ppo_lr), then the headline metrics, NaN where a cell has none:
//   eval_episodes and the means of /eval/summary (success_rate, mission_time_s,
//   episode_return, delivered, delivered_on_time, on_time_rate, deaths, energy_wh,
//   distance_km), eval_wall_s, and from /train/curve train_iterations, train_env_steps,
//   train_agent_steps, train_wall_s, train_final_success_rate, train_final_episode_return.
// The root attributes are those of every result file; its `config` is the sweep's base
// configuration with the canonical sweep.* lists: the manifest that check_manifest reads.
#pragma once

#include <filesystem>
#include <vector>

#include "core/io/table.h"
#include "core/results/run_metadata.h"
#include "core/sweep/cell.h"

namespace uavmarl::sweep {

inline constexpr const char* kSummaryTable = "cells";

std::filesystem::path summary_path(const std::filesystem::path& folder);

// The table of CELLS as their files now are (cells with no file are todo).
h5::Table summary_table(const std::vector<SweepCell>& cells, const SweepSpec& spec);

// Writes FOLDER/sweep.h5 atomically, through a partial file of this process's own (two
// shards may finish at once), with METADATA's attributes and TABLE as /cells.
void write_summary(const std::filesystem::path& folder, const h5::Table& table,
                   const RunMetadata& metadata);

// Throws UsageError (mismatch_message) when FOLDER/sweep.h5 records a different sweep
// configuration than BASE (a changed axis list, a changed key), or is not a sweep summary.
void check_manifest(const std::filesystem::path& folder, const config::Config& base);

}  // namespace uavmarl::sweep
