// A facility of the grid as the importer writes it (core/osm/OSM.md): its OSM object, its
// unique name, its cell, and its role in the scenario file.
#pragma once

#include <string>

#include "core/env/scenario.h"
#include "core/osm/osm_facility.h"

namespace uavmarl::osm {

struct PlacedFacility {
  OsmFacility source;  // source.name is the unique name written to the file
  Cell cell;
  FacilityRole role = FacilityRole::kClinic;
  std::string shares_cell_with;  // spare rows: the facility that kept the cell
};

// The order of the depot rule and of the rows: the larger footprint first, then the name,
// then the OSM object (type, id), so that the result never depends on the file's order.
bool larger_first(const OsmFacility& a, const OsmFacility& b);

// "'Name' (w123)"
std::string describe(const OsmFacility& f);

}  // namespace uavmarl::osm
