#include "core/osm/import_report.h"

#include <cstdio>

#include "core/osm/facility_csv.h"
#include "core/osm/grid_box.h"

namespace uavmarl::osm {

namespace {

// The keys that place the file: the centre always, the grid where it is not the default.
std::string placing_keys(const EnvConfig& config) {
  std::string keys = "--scenario.center_lat " + format_degrees(config.center_lat) +
                     " --scenario.center_lon " + format_degrees(config.center_lon);
  const EnvConfig defaults;
  char grid[128];
  if (config.grid_width != defaults.grid_width || config.grid_height != defaults.grid_height ||
      config.cell_m != defaults.cell_m) {
    std::snprintf(grid, sizeof grid, " --grid.width %d --grid.height %d --grid.cell_m %g",
                  config.grid_width, config.grid_height, config.cell_m);
    keys += grid;
  }
  return keys;
}

}  // namespace

std::string import_summary(const OsmImport& import, const OsmImportRequest& request,
                           const EnvConfig& config, const std::string& out_path, double seconds) {
  char read[512];
  std::snprintf(read, sizeof read,
                "%s: %llu nodes, %llu ways, %llu relations; %zu hospitals and clinics, %zu "
                "outside the grid's box (%s)\n",
                request.osm_path.c_str(), static_cast<unsigned long long>(import.nodes_read),
                static_cast<unsigned long long>(import.ways_read),
                static_cast<unsigned long long>(import.relations_read), import.facilities_in_file,
                import.outside_grid, describe(grid_box(config)).c_str());
  char written[512];
  std::snprintf(written, sizeof written,
                "%s: %zu depots, %zu clinics, %zu spares, imported and written in %.2f s\n",
                out_path.c_str(), import.count(FacilityRole::kDepot),
                import.count(FacilityRole::kClinic), import.count(FacilityRole::kSpare), seconds);
  return std::string(read) + written + "draw it again with: uavmarl scenario --scenario " +
         out_path + " " + placing_keys(config) + "\n";
}

std::string import_warnings(const OsmImport& import) {
  std::string text;
  for (size_t i = 0; i < import.warnings.size() && i < kWarningsShown; ++i) {
    text += "warning: " + import.warnings[i] + "\n";
  }
  if (import.warnings.size() > kWarningsShown) {
    text += "warning: ... and " + std::to_string(import.warnings.size() - kWarningsShown) +
            " more (spare rows are marked in the file)\n";
  }
  return text;
}

}  // namespace uavmarl::osm
