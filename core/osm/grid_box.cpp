#include "core/osm/grid_box.h"

#include <cstdio>

#include "core/env/projection.h"

namespace uavmarl::osm {

GridBox grid_box(const EnvConfig& config) {
  const LocalPlane plane(config.center_lat, config.center_lon);
  const double half_width_m = config.grid_width * config.cell_m / 2.0;
  const double half_height_m = config.grid_height * config.cell_m / 2.0;
  return {plane.lat_of({0.0, -half_height_m}), plane.lat_of({0.0, half_height_m}),
          plane.lon_of({-half_width_m, 0.0}), plane.lon_of({half_width_m, 0.0})};
}

std::string describe(const GridBox& box) {
  char text[128];
  std::snprintf(text, sizeof text, "lat %.5f to %.5f, lon %.5f to %.5f", box.south_lat,
                box.north_lat, box.west_lon, box.east_lon);
  return text;
}

std::optional<Cell> grid_cell(double lat, double lon, const EnvConfig& config) {
  const Cell c = project_to_grid(lat, lon, config);
  if (c.x < 0 || c.y < 0 || c.x >= config.grid_width || c.y >= config.grid_height) {
    return std::nullopt;
  }
  return c;
}

}  // namespace uavmarl::osm
