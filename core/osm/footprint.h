// A facility's footprint on the grid's plane (core/env/projection.h): its area and its
// area-weighted centroid, which for an L-shaped hospital lies where the building mass is,
// unlike the mean of its vertices (which follows how densely each side was drawn).
//
// A ring is a list of vertices in order, closed or not (the closing edge is implied).
// A multipolygon is outer rings minus inner rings: area = sum |A_outer| - sum |A_inner|,
// centroid = the same weighted sum of the rings' centroids over that area. Where the area
// is not positive (a line, a degenerate ring, inners covering outers), the footprint is
// 0 m2 at the mean of the distinct vertices, so every object keeps a position.
#pragma once

#include <vector>

#include "core/env/projection.h"

namespace uavmarl::osm {

struct Footprint {
  PlanePoint centroid;
  double area_m2 = 0.0;
};

using Ring = std::vector<PlanePoint>;

// Shoelace area (absolute) and centroid of one ring.
Footprint ring_footprint(const Ring& ring);

Footprint multipolygon_footprint(const std::vector<Ring>& outer, const std::vector<Ring>& inner);

// Mean of the vertices, the closing duplicate of a closed ring counted once; area 0.
Footprint vertex_mean(const std::vector<Ring>& rings);

}  // namespace uavmarl::osm
