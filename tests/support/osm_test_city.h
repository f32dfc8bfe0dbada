// A small OpenStreetMap extract the OSM tests write themselves (XML; the PBF tests convert
// it with Debian's osmium tool): every case of core/osm/OSM.md in one city around the
// default centre (Brussels), placed by cell so that the expected rows are known.
//
//   Campus Hospital   relation r1, multipolygon: outer ring as two ways, an inner hole;
//                     600 m x 600 m minus 200 m x 200 m: the largest footprint
//   Way Hospital      way w10, closed, 200 m x 200 m, healthcare=hospital
//   Node Hospital     node n1, amenity=hospital (footprint 0)
//   Long Clinic       way w13, 700 m x 100 m, most vertices on its west end: placed at its
//                     area-weighted centroid, a cell east of the mean of its vertices
//   clinic n2         unnamed node, healthcare=clinic
//   clinic w11        unnamed closed way, amenity=clinic
//   Twin Clinic       node n3, and Twin Clinic B, node n8, in the same cell
//   Same Name         nodes n9 and n10, two clinics of one name in different cells
//   ignored           School (amenity=school), Pharmacy (healthcare=pharmacy), a street way
//   left out          Broken Relation (r2, a multipolygon whose only member is a node)
//   outside           Far Hospital (a node), Far Way Hospital (a way 20 km east)
#pragma once

#include <string>

#include "core/env/env_config.h"
#include "core/env/scenario.h"

namespace uavmarl::test {

// The cell each facility's position is drawn in (cell centres, except where noted).
inline constexpr Cell kCampusCell{8, 22};  // centre of the outer square
inline constexpr Cell kWayHospitalCell{20, 20};
inline constexpr Cell kNodeHospitalCell{5, 5};
inline constexpr Cell kUnnamedNodeCell{10, 10};
inline constexpr Cell kUnnamedWayCell{25, 8};
inline constexpr Cell kTwinCell{12, 12};
inline constexpr Cell kLongClinicCell{22, 26};
inline constexpr Cell kSameNameCells[2] = {{15, 3}, {3, 15}};

// The extract's XML text for `config`'s grid (default: the product's defaults).
std::string osm_test_city_xml(const EnvConfig& config = EnvConfig{});

}  // namespace uavmarl::test
