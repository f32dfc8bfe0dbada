// A city from OpenStreetMap (core/osm/OSM.md): the hospitals and clinics of an extract
// that fall in the grid around scenario.center_lat/lon, named, one per cell, with the depot
// rule applied, as the rows of a scenario file. `uavmarl scenario --osm` writes them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/env/env_config.h"
#include "core/osm/placed_facility.h"

namespace uavmarl::osm {

struct OsmImportRequest {
  std::string osm_path;
  std::vector<std::string> depot_names;  // --depot, in order
  int threads = 0;                       // PBF decoding; 0: all cores
};

struct OsmImport {
  std::vector<PlacedFacility> rows;  // file order: depots, then clinics, then spares
  std::vector<std::string> warnings;
  size_t facilities_in_file = 0;
  size_t outside_grid = 0;
  uint64_t nodes_read = 0;
  uint64_t ways_read = 0;
  uint64_t relations_read = 0;
  size_t count(FacilityRole role) const;
};

// Throws UsageError for an unreadable extract, a bad --depot, or too few depots (hospitals)
// or clinics in the grid for config.depots and config.clinics, saying how many were found.
OsmImport import_osm(const OsmImportRequest& request, const EnvConfig& config);

// The scenario file of `import`, with comments saying where it came from and the keys that
// place it (the centre and the grid), since the file alone does not carry them.
std::string import_csv(const OsmImport& import, const OsmImportRequest& request,
                       const EnvConfig& config);

}  // namespace uavmarl::osm
