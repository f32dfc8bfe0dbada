// Which facilities become depots (core/osm/OSM.md): the ones named with `--depot NAME`, in
// the order given, then the largest hospitals by footprint area (nodes count as 0 m2; ties
// by name, then OSM object) until there are `scenario.depots` of them. Every other facility
// that kept its cell is a clinic. A cell's loser is already a spare (core/osm/cell_sharing.h)
// and is never a depot.
#pragma once

#include <string>
#include <vector>

#include "core/osm/placed_facility.h"

namespace uavmarl::osm {

// The indices into `in_grid` of the names given with --depot. Throws UsageError for a name
// given twice, more names than `depots`, a facility outside the grid (naming its cell, from
// `outside_grid`), or an unknown name (with the close matches among `in_grid`).
std::vector<size_t> resolve_depot_names(const std::vector<std::string>& names,
                                        const std::vector<PlacedFacility>& in_grid,
                                        const std::vector<PlacedFacility>& outside_grid,
                                        int depots);

// Sets the roles of the facilities that are not spares and returns the depots in file
// order. Throws UsageError when fewer than `depots` hospitals (besides the named depots)
// are left, saying how many were found; `origin` names the extract.
std::vector<size_t> choose_depots(std::vector<PlacedFacility>& facilities,
                                  const std::vector<size_t>& named, int depots,
                                  const std::string& origin);

}  // namespace uavmarl::osm
