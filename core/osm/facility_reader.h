// Reads the hospitals and clinics of an OpenStreetMap extract with libosmium
// (core/osm/OSM.md): `.osm` XML, `.osm.pbf` (zlib or lz4 blocks), `.osm.gz`, `.osm.bz2`.
//
// One read, as libosmium streams a sorted extract (nodes, then ways, then relations; every
// extract from osmium-tool or the usual download sites is): XML parsing is the cost
// (core/osm/OSM.md, section 8), so the file is read only once.
// - Nodes: facility nodes, and the locations of the nodes within kOutlineMargin_m of the
//   grid's box (a facility's outline reaches at most that far past its centroid); memory
//   follows the area around the grid, not the extract.
// - Ways: facility ways, and the node ids of every way with a node kept above (the members
//   of a multipolygon come before the relation that names them).
// - Relations: facility multipolygons, joined from their member ways.
// A way is placed at its area-weighted centroid if it is closed (else at the mean of its
// nodes, footprint 0), a relation at the centroid of its rings (core/osm/footprint.h). A
// facility with no node near the grid is counted as outside it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/env/env_config.h"
#include "core/osm/osm_facility.h"

namespace uavmarl::osm {

// How far past the grid's box node locations are kept: more than any hospital campus spans.
inline constexpr double kOutlineMargin_m = 5000.0;

struct OsmReadResult {
  std::vector<OsmFacility> facilities;  // with a position; some may lie outside the grid
  size_t facilities_far = 0;            // ways and relations with no node near the grid
  std::vector<std::string> warnings;    // objects left out or placed approximately, and why
  uint64_t nodes_read = 0;
  uint64_t ways_read = 0;
  uint64_t relations_read = 0;
};

// Footprints are measured on the grid's plane (core/env/projection.h), around
// config.center_lat/lon. `threads` decode PBF blocks (0: all cores). Throws UsageError
// naming `path` when it is missing, not a file, of an unknown format, not a readable
// extract (truncated XML, garbage PBF; with libosmium's reason), or not sorted.
OsmReadResult read_osm_facilities(const std::string& path, const EnvConfig& config,
                                  int threads = 0);

// The file names read_osm_facilities accepts, for messages: ".osm, .osm.pbf, ...".
const char* supported_osm_suffixes();

}  // namespace uavmarl::osm
