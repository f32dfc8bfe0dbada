// Every imported facility gets a name the scenario file can hold and a user can type after
// `--depot` (core/osm/OSM.md):
// - the `name` tag, with control characters turned into spaces, double quotes into single
//   ones (the CSV reader has no escape for them) and the ends trimmed;
// - an unnamed facility: "<kind> <object>", e.g. "clinic n123", "hospital w45", stable
//   across runs because OSM ids are;
// - a name taken by an earlier facility (objects in type then id order) gets " (2)",
//   " (3)", ... so that names are unique.
#pragma once

#include <vector>

#include "core/osm/osm_facility.h"

namespace uavmarl::osm {

// Rewrites each facility's name as above.
void assign_names(std::vector<OsmFacility>& facilities);

}  // namespace uavmarl::osm
