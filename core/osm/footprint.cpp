#include "core/osm/footprint.h"

#include <cmath>

namespace uavmarl::osm {
namespace {

// Below this a ring has no usable area (about a 1 mm square): its centroid would be noise.
constexpr double kMinArea_m2 = 1e-6;

bool closes(const Ring& ring) {
  return ring.size() > 1 && ring.front().east_m == ring.back().east_m &&
         ring.front().north_m == ring.back().north_m;
}

struct SignedRing {
  double area_m2 = 0.0;  // signed: positive counter-clockwise
  PlanePoint centroid;
};

// Shoelace over vertices taken relative to the first one, so that coordinates kilometres
// from the centre do not cancel away the area of a small building.
SignedRing signed_ring(const Ring& ring) {
  SignedRing out;
  const size_t n = closes(ring) ? ring.size() - 1 : ring.size();
  if (n < 3) return out;
  const PlanePoint origin = ring[0];
  double twice_area = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const PlanePoint& a = ring[i];
    const PlanePoint& b = ring[(i + 1) % n];
    const double ax = a.east_m - origin.east_m, ay = a.north_m - origin.north_m;
    const double bx = b.east_m - origin.east_m, by = b.north_m - origin.north_m;
    const double cross = ax * by - bx * ay;
    twice_area += cross;
    cx += (ax + bx) * cross;
    cy += (ay + by) * cross;
  }
  out.area_m2 = twice_area / 2.0;
  if (std::fabs(out.area_m2) < kMinArea_m2) return SignedRing{};
  out.centroid = {origin.east_m + cx / (3.0 * twice_area),
                  origin.north_m + cy / (3.0 * twice_area)};
  return out;
}

}  // namespace

Footprint ring_footprint(const Ring& ring) {
  const SignedRing r = signed_ring(ring);
  if (r.area_m2 == 0.0) return vertex_mean({ring});
  return {r.centroid, std::fabs(r.area_m2)};
}

Footprint multipolygon_footprint(const std::vector<Ring>& outer, const std::vector<Ring>& inner) {
  double area_m2 = 0.0;
  double east = 0.0;
  double north = 0.0;
  auto add = [&](const std::vector<Ring>& rings, double sign) {
    for (const Ring& ring : rings) {
      const SignedRing r = signed_ring(ring);
      const double weight = sign * std::fabs(r.area_m2);
      area_m2 += weight;
      east += weight * r.centroid.east_m;
      north += weight * r.centroid.north_m;
    }
  };
  add(outer, 1.0);
  add(inner, -1.0);
  if (area_m2 < kMinArea_m2) {
    std::vector<Ring> all = outer;
    all.insert(all.end(), inner.begin(), inner.end());
    return vertex_mean(all);
  }
  return {{east / area_m2, north / area_m2}, area_m2};
}

Footprint vertex_mean(const std::vector<Ring>& rings) {
  double east = 0.0;
  double north = 0.0;
  size_t count = 0;
  for (const Ring& ring : rings) {
    const size_t n = closes(ring) ? ring.size() - 1 : ring.size();
    for (size_t i = 0; i < n; ++i) {
      east += ring[i].east_m;
      north += ring[i].north_m;
      ++count;
    }
  }
  if (count == 0) return {};
  return {{east / static_cast<double>(count), north / static_cast<double>(count)}, 0.0};
}

}  // namespace uavmarl::osm
