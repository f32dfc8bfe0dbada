#include "core/osm/osm_import.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/error.h"
#include "core/osm/cell_sharing.h"
#include "core/osm/depot_rule.h"
#include "core/osm/facility_csv.h"
#include "core/osm/facility_names.h"
#include "core/osm/facility_reader.h"
#include "core/osm/grid_box.h"

namespace uavmarl::osm {
namespace {

struct Split {
  std::vector<PlacedFacility> in_grid;
  std::vector<PlacedFacility> outside_grid;
};

// Rounds to the written coordinates first, so the cell is the one `--scenario` will compute.
Split split_by_grid(std::vector<OsmFacility> facilities, const EnvConfig& config) {
  Split split;
  for (OsmFacility& f : facilities) {
    f.lat = as_written(f.lat);
    f.lon = as_written(f.lon);
    const Cell cell = project_to_grid(f.lat, f.lon, config);
    const bool inside = grid_cell(f.lat, f.lon, config).has_value();
    PlacedFacility placed{std::move(f), cell, FacilityRole::kClinic, {}};
    (inside ? split.in_grid : split.outside_grid).push_back(std::move(placed));
  }
  return split;
}

// Depots in the rule's order, then clinics and spares each in larger_first order.
std::vector<PlacedFacility> file_order(std::vector<PlacedFacility> facilities,
                                       const std::vector<size_t>& depots) {
  std::vector<PlacedFacility> rows;
  for (const size_t i : depots) rows.push_back(facilities[i]);
  std::vector<size_t> rest(facilities.size());
  std::iota(rest.begin(), rest.end(), size_t{0});
  std::sort(rest.begin(), rest.end(), [&](size_t a, size_t b) {
    return larger_first(facilities[a].source, facilities[b].source);
  });
  for (const FacilityRole role : {FacilityRole::kClinic, FacilityRole::kSpare}) {
    for (const size_t i : rest) {
      if (facilities[i].role == role) rows.push_back(facilities[i]);
    }
  }
  return rows;
}

void check_clinics(const OsmImport& import, const EnvConfig& config, const std::string& origin) {
  const size_t clinics = import.count(FacilityRole::kClinic);
  if (static_cast<int>(clinics) >= config.clinics) return;
  throw UsageError(origin + ": found " + std::to_string(clinics) +
                   " clinics (facilities with a cell of their own, besides the depots) in the "
                   "grid's box, need scenario.clinics = " +
                   std::to_string(config.clinics) +
                   "; lower --scenario.clinics, enlarge the grid or move "
                   "scenario.center_lat/center_lon");
}

}  // namespace

size_t OsmImport::count(FacilityRole role) const {
  return static_cast<size_t>(std::count_if(
      rows.begin(), rows.end(), [&](const PlacedFacility& f) { return f.role == role; }));
}

OsmImport import_osm(const OsmImportRequest& request, const EnvConfig& config) {
  OsmReadResult read = read_osm_facilities(request.osm_path, config, request.threads);
  OsmImport import;
  import.warnings = std::move(read.warnings);
  import.facilities_in_file = read.facilities.size() + read.facilities_far;
  import.nodes_read = read.nodes_read;
  import.ways_read = read.ways_read;
  import.relations_read = read.relations_read;

  assign_names(read.facilities);
  Split split = split_by_grid(std::move(read.facilities), config);
  import.outside_grid = split.outside_grid.size() + read.facilities_far;
  const std::string origin = request.osm_path;
  const std::vector<size_t> named =
      resolve_depot_names(request.depot_names, split.in_grid, split.outside_grid, config.depots);
  std::vector<bool> is_named(split.in_grid.size(), false);
  for (const size_t i : named) is_named[i] = true;
  for (std::string& w : share_cells(split.in_grid, is_named)) import.warnings.push_back(w);
  const std::vector<size_t> depots = choose_depots(split.in_grid, named, config.depots, origin);
  import.rows = file_order(std::move(split.in_grid), depots);
  check_clinics(import, config, origin);
  return import;
}

std::string import_csv(const OsmImport& import, const OsmImportRequest& request,
                       const EnvConfig& config) {
  const std::string centre = "--scenario.center_lat " + format_degrees(config.center_lat) +
                             " --scenario.center_lon " + format_degrees(config.center_lon);
  char grid[160];
  std::snprintf(grid, sizeof grid, "--grid.width %d --grid.height %d --grid.cell_m %g",
                config.grid_width, config.grid_height, config.cell_m);
  return facility_csv(import.rows,
                      {"Hospitals and clinics imported from OpenStreetMap (" + request.osm_path +
                           ") by `uavmarl scenario --osm`; the rule is in core/osm/OSM.md.",
                       "Data (c) OpenStreetMap contributors, ODbL.",
                       "The cells hold for this centre and grid only; read it with",
                       "  --scenario FILE " + centre + " " + grid,
                       std::to_string(import.count(FacilityRole::kDepot)) + " depots, " +
                           std::to_string(import.count(FacilityRole::kClinic)) + " clinics, " +
                           std::to_string(import.count(FacilityRole::kSpare)) +
                           " spares (sharing a cell with another facility; never used)."});
}

}  // namespace uavmarl::osm
