#include "core/sweep/cell.h"

#include <cctype>
#include <map>

#include "core/config/value_text.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/sweep/sweep_keys.h"

namespace uavmarl::sweep {
namespace {

constexpr std::string_view kCellOrigin = "sweep cell";

// The point of the product that INDEX names, one value index per axis, last axis fastest.
std::vector<size_t> point_of(size_t index, const std::vector<size_t>& sizes) {
  std::vector<size_t> point(sizes.size());
  for (size_t a = sizes.size(); a-- > 0;) {
    point[a] = index % sizes[a];
    index /= sizes[a];
  }
  return point;
}

config::Config cell_config(const config::Config& base) {
  config::Config config = base;
  for (const config::KeySpec& spec : base.schema().keys()) {
    if (is_sweep_key(spec.name)) {
      config.set(spec.name, config::format_value(spec.default_value, spec.type),
                 config::kDefaultOrigin);
    }
  }
  return config;
}

SweepCell make_cell(const config::Config& base, const SweepSpec& spec, size_t index,
                    const std::filesystem::path& folder) {
  std::vector<size_t> sizes = {spec.algorithms.size(), spec.fleet.values.size(),
                               spec.arrival.values.size()};
  for (const Axis& axis : spec.extra) sizes.push_back(axis.values.size());
  sizes.push_back(spec.seeds.values.size());
  const std::vector<size_t> point = point_of(index, sizes);

  SweepCell cell(cell_config(base));
  cell.index = index;
  const AlgorithmChoice& algorithm = spec.algorithms[point[0]];
  cell.algorithm = algorithm.name;
  cell.kind = algorithm.kind;
  const std::string& fleet = spec.fleet.values[point[1]];
  const std::string& arrival = spec.arrival.values[point[2]];
  const std::string& seed = spec.seeds.values[point.back()];
  for (size_t a = 0; a < spec.extra.size(); ++a) {
    cell.extra.emplace_back(spec.extra[a].key, spec.extra[a].values[point[3 + a]]);
  }
  config::Config& config = cell.config;
  config.set(cell.kind == CellKind::kLearning ? "train.algo" : "eval.policy", cell.algorithm,
             kCellOrigin);
  config.set(spec.fleet.key, fleet, kCellOrigin);
  config.set(spec.arrival.key, arrival, kCellOrigin);
  config.set(spec.seeds.key, seed, kCellOrigin);
  for (const auto& [key, value] : cell.extra) config.set(key, value, kCellOrigin);
  cell.name = cell_name(cell.algorithm, fleet, arrival, seed, cell.extra);
  cell.path = folder / (cell.name + ".h5");
  config.set("run.out", cell.path.string(), kCellOrigin);
  cell.fleet_size = config.get_int("fleet.size");
  cell.arrival_rate = config.get_real("tasks.arrival_rate");
  cell.seed = config.get_int("run.seed");
  cell.key =
      "algo=" + cell.algorithm + " fleet=" + fleet + " arrival_rate=" + arrival + " seed=" + seed;
  for (const auto& [key, value] : cell.extra) cell.key += " " + key + "=" + value;
  return cell;
}

}  // namespace

std::string filesystem_safe(std::string_view text) {
  std::string safe(text);
  for (char& c : safe) {
    const bool kept =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
    if (!kept) c = '_';
  }
  return safe;
}

std::string cell_name(const std::string& algorithm, const std::string& fleet,
                      const std::string& arrival, const std::string& seed,
                      const std::vector<std::pair<std::string, std::string>>& extra) {
  std::string name = algorithm + "-n" + fleet + "-l" + arrival + "-s" + seed;
  for (const auto& [key, value] : extra) name += "_" + key + "-" + value;
  return filesystem_safe(name);
}

std::vector<SweepCell> enumerate_cells(const config::Config& base, const SweepSpec& spec,
                                       const std::filesystem::path& folder) {
  std::vector<SweepCell> cells;
  const size_t count = spec.cell_count();
  cells.reserve(count);
  std::map<std::string, size_t> index_by_name;
  for (size_t index = 0; index < count; ++index) {
    SweepCell cell = make_cell(base, spec, index, folder);
    // Keys that check each other (the fleet against the grid, say) refuse a cell here,
    // before anything runs.
    try {
      (void)env_config_from(cell.config);
    } catch (const UsageError& error) {
      throw UsageError("sweep cell " + std::to_string(index) + " (" + cell.key +
                       "): " + error.what());
    }
    const auto [it, added] = index_by_name.emplace(cell.name, index);
    if (!added) {
      throw UsageError("sweep cells " + std::to_string(it->second) + " and " +
                       std::to_string(index) + " would both write '" + cell.name +
                       ".h5' (their values differ only in characters a file name cannot "
                       "hold); change one of the values");
    }
    cells.push_back(std::move(cell));
  }
  return cells;
}

}  // namespace uavmarl::sweep
