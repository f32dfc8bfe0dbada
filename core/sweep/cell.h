// The cells of a sweep: one per point of the product of its axes, enumerated in a fixed
// order, index 0..C-1, the last axis fastest:
//   algorithm (as listed), fleet size, arrival rate, each extra axis (as given), seed.
// So `--algo ppo,greedy --fleet 4,8 --seeds 0-1` is ppo-n4 s0, ppo-n4 s1, ppo-n8 s0, ...,
// greedy-n8 s1. A cell's configuration is the sweep's base configuration with the cell's
// values set (and the sweep.* lists back at their defaults: a cell is one run), and its
// file is FOLDER/NAME.h5, NAME being <algorithm>-n<fleet>-l<arrival>-s<seed> as for a
// single run, then _<key>-<value> for each extra axis, in filesystem-safe characters.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.h"
#include "core/sweep/sweep_spec.h"

namespace uavmarl::sweep {

struct SweepCell {
  explicit SweepCell(config::Config cell_config) : config(std::move(cell_config)) {}

  size_t index = 0;
  std::string algorithm;
  CellKind kind = CellKind::kHeuristic;
  int fleet_size = 0;
  double arrival_rate = 0.0;
  int seed = 0;
  std::vector<std::pair<std::string, std::string>> extra;  // key, canonical value
  // "algo=ppo fleet=8 arrival_rate=0.2 seed=0 ppo.lr=0.001": what the cell is.
  std::string key;
  std::string name;            // "ppo-n8-l0.2-s0_ppo.lr-0.001", the file name without ".h5"
  std::filesystem::path path;  // FOLDER/NAME.h5
  config::Config config;
};

// The cells of SPEC over BASE, writing into FOLDER. Throws UsageError when a cell's
// configuration is refused (keys that check each other) or two cells would share a name.
std::vector<SweepCell> enumerate_cells(const config::Config& base, const SweepSpec& spec,
                                       const std::filesystem::path& folder);

// TEXT with every character outside [A-Za-z0-9._+-] replaced by '_'.
std::string filesystem_safe(std::string_view text);

// <algorithm>-n<fleet>-l<arrival>-s<seed>[_<key>-<value>...]
std::string cell_name(const std::string& algorithm, const std::string& fleet,
                      const std::string& arrival, const std::string& seed,
                      const std::vector<std::pair<std::string, std::string>>& extra);

}  // namespace uavmarl::sweep
