// Which OpenStreetMap objects are medical facilities (core/osm/OSM.md): those tagged
// amenity=hospital|clinic or healthcare=hospital|clinic. Either tag saying hospital makes a
// hospital (a depot candidate); otherwise a clinic. Everything else, including other
// healthcare values (pharmacy, doctor, dentist), is not a facility.
#pragma once

#include <optional>

#include "core/osm/osm_facility.h"

namespace uavmarl::osm {

// The values of the object's `amenity` and `healthcare` tags, nullptr where absent.
std::optional<FacilityKind> facility_kind(const char* amenity, const char* healthcare);

}  // namespace uavmarl::osm
