#include "core/osm/placed_facility.h"

#include <tuple>

namespace uavmarl::osm {

bool larger_first(const OsmFacility& a, const OsmFacility& b) {
  if (a.footprint_m2 != b.footprint_m2) return a.footprint_m2 > b.footprint_m2;
  return std::tie(a.name, a.type, a.id) < std::tie(b.name, b.type, b.id);
}

std::string describe(const OsmFacility& f) { return "'" + f.name + "' (" + osm_reference(f) + ")"; }

}  // namespace uavmarl::osm
