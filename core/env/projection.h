// The equirectangular projection of core/env/RULES.md section 1, in one place: the grid
// (core/env/scenario.cpp) and the OpenStreetMap import (core/osm/) must put a point in the
// same cell, so both take their metres per degree from here.
#pragma once

#include <cmath>
#include <numbers>

namespace uavmarl {

inline constexpr double kMetresPerDegreeLon = 111320.0;  // at the equator, scaled by cos(lat0)
inline constexpr double kMetresPerDegreeLat = 110574.0;

// Metres east and north of a centre, on the plane the grid is laid on.
struct PlanePoint {
  double east_m = 0.0;
  double north_m = 0.0;
};

class LocalPlane {
 public:
  LocalPlane(double center_lat, double center_lon)
      : center_lat_(center_lat),
        center_lon_(center_lon),
        cos_center_lat_(std::cos(center_lat * std::numbers::pi / 180.0)) {}

  // The product in this order, as the grid has always computed it: a point on a cell
  // boundary must fall on the same side as before.
  PlanePoint to_plane(double lat, double lon) const {
    return {(lon - center_lon_) * kMetresPerDegreeLon * cos_center_lat_,
            (lat - center_lat_) * kMetresPerDegreeLat};
  }
  double lat_of(PlanePoint p) const { return center_lat_ + p.north_m / kMetresPerDegreeLat; }
  double lon_of(PlanePoint p) const {
    return center_lon_ + p.east_m / (kMetresPerDegreeLon * cos_center_lat_);
  }

 private:
  double center_lat_;
  double center_lon_;
  double cos_center_lat_;
};

}  // namespace uavmarl
