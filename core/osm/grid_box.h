// The part of the world the grid covers (core/env/RULES.md section 1): a facility is inside
// exactly when the product's own projection (project_to_grid) puts it in a cell of the
// grid, so an imported facility can never fall outside when `--scenario` reads it back.
// The lat/lon box is that region's outline, for messages.
#pragma once

#include <optional>
#include <string>

#include "core/env/env_config.h"
#include "core/env/scenario.h"

namespace uavmarl::osm {

struct GridBox {
  double south_lat = 0.0;
  double north_lat = 0.0;
  double west_lon = 0.0;
  double east_lon = 0.0;
};

GridBox grid_box(const EnvConfig& config);

// "lat 50.79268 to 50.90072, lon 4.26727 to 4.43773"
std::string describe(const GridBox& box);

// The cell of (lat, lon), or nothing when it lies outside the grid.
std::optional<Cell> grid_cell(double lat, double lon, const EnvConfig& config);

}  // namespace uavmarl::osm
