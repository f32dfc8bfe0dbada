// The facility table of an imported city, in exactly the format `--scenario` reads
// (core/env/scenario.cpp: `name,role,lat,lon`, `#` comments): depots first, then clinics,
// then spare rows, each spare after a comment naming the facility that kept its cell.
// Coordinates carry 7 decimals, OSM's own precision (about 1 cm); cells are computed from
// the coordinates as written (as_written), so the file reads back into the same cells.
#pragma once

#include <string>
#include <vector>

#include "core/osm/placed_facility.h"

namespace uavmarl::osm {

std::string format_degrees(double degrees);
// The value `--scenario` reads back from format_degrees(degrees).
double as_written(double degrees);

// `comments` are written first, each as a `# ` line; `rows` in the order given.
std::string facility_csv(const std::vector<PlacedFacility>& rows,
                         const std::vector<std::string>& comments);

}  // namespace uavmarl::osm
