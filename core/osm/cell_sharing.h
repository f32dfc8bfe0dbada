// Two facilities in one cell (core/osm/OSM.md). The scenario file may hold any number of
// rows in a cell, but the simulator refuses two used facilities there (core/env/RULES.md
// section 1), and `spare` rows are never used. So one facility keeps the cell and every
// other one there is written as a spare row: kept in the file for the user to see or edit,
// with a warning naming both. The cell goes to a depot named with --depot, then to a
// hospital over a clinic, then in larger_first order (core/osm/placed_facility.h).
#pragma once

#include <string>
#include <vector>

#include "core/osm/placed_facility.h"

namespace uavmarl::osm {

// Marks the facilities that lose their cell as spares (role, shares_cell_with) and returns
// one warning per spare. `named_depot[i]` says facility i was named with --depot; two named
// depots in one cell are a UsageError naming both and the cell.
std::vector<std::string> share_cells(std::vector<PlacedFacility>& facilities,
                                     const std::vector<bool>& named_depot);

}  // namespace uavmarl::osm
