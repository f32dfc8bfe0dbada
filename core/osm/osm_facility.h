// A hospital or clinic as read from an OpenStreetMap extract, before the depot rule of
// core/osm/OSM.md: where it stands (a node's location, or the area-weighted centroid of a
// way's or multipolygon's footprint) and how large that footprint is (0 for a node).
#pragma once

#include <cstdint>
#include <string>

namespace uavmarl::osm {

// OSM ids are unique per object type only, so a facility is named by both.
enum class ObjectType : char { kNode = 'n', kWay = 'w', kRelation = 'r' };

enum class FacilityKind { kHospital, kClinic };

struct OsmFacility {
  ObjectType type = ObjectType::kNode;
  int64_t id = 0;
  FacilityKind kind = FacilityKind::kClinic;
  std::string name;  // the `name` tag; empty when the object has none
  double lat = 0.0;
  double lon = 0.0;
  double footprint_m2 = 0.0;
};

// "n123", "w45", "r6": osmium's notation, short enough for messages and generated names.
inline std::string osm_reference(ObjectType type, int64_t id) {
  return static_cast<char>(type) + std::to_string(id);
}
inline std::string osm_reference(const OsmFacility& f) { return osm_reference(f.type, f.id); }

inline const char* kind_name(FacilityKind kind) {
  return kind == FacilityKind::kHospital ? "hospital" : "clinic";
}

}  // namespace uavmarl::osm
