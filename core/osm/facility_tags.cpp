#include "core/osm/facility_tags.h"

#include <cstring>

namespace uavmarl::osm {
namespace {

bool is(const char* value, const char* wanted) {
  return value != nullptr && std::strcmp(value, wanted) == 0;
}

}  // namespace

std::optional<FacilityKind> facility_kind(const char* amenity, const char* healthcare) {
  if (is(amenity, "hospital") || is(healthcare, "hospital")) return FacilityKind::kHospital;
  if (is(amenity, "clinic") || is(healthcare, "clinic")) return FacilityKind::kClinic;
  return std::nullopt;
}

}  // namespace uavmarl::osm
