#include "core/osm/import_report.h"

#include <cstdio>

#include "core/osm/facility_csv.h"
#include "core/osm/grid_box.h"

namespace uavmarl::osm {

std::string import_summary(const OsmImport& import, const OsmImportRequest& request,
                           const EnvConfig& config, const std::string& out_path, double seconds) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "%s: %llu nodes, %llu ways, %llu relations read in %.2f s; %zu hospitals and "
                "clinics, %zu outside the grid's box (%s)\n"
                "%s: %zu depots, %zu clinics, %zu spares\n"
                "draw it again with: uavmarl scenario --scenario %s --scenario.center_lat %s "
                "--scenario.center_lon %s\n",
                request.osm_path.c_str(), static_cast<unsigned long long>(import.nodes_read),
                static_cast<unsigned long long>(import.ways_read),
                static_cast<unsigned long long>(import.relations_read), seconds,
                import.facilities_in_file, import.outside_grid, describe(grid_box(config)).c_str(),
                out_path.c_str(), import.count(FacilityRole::kDepot),
                import.count(FacilityRole::kClinic), import.count(FacilityRole::kSpare),
                out_path.c_str(), format_degrees(config.center_lat).c_str(),
                format_degrees(config.center_lon).c_str());
  return text;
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
