// core/osm/grid_box.h and core/osm/facility_csv.h: inside the grid exactly when the
// product's projection says so, and coordinates that read back into the same cell.
#include <gtest/gtest.h>

#include "core/env/projection.h"
#include "core/osm/facility_csv.h"
#include "core/osm/grid_box.h"

namespace uavmarl::osm {
namespace {

TEST(GridBox, TheBoxIsTheGridAroundTheCentre) {
  const EnvConfig config;
  const GridBox box = grid_box(config);
  const double half_width_m = config.grid_width * config.cell_m / 2.0;
  EXPECT_NEAR(box.north_lat - box.south_lat, 2 * half_width_m / kMetresPerDegreeLat, 1e-12);
  EXPECT_LT(box.west_lon, config.center_lon);
  EXPECT_GT(box.east_lon, config.center_lon);
  // Just inside each edge is in the grid's edge cells, just outside is not.
  constexpr double kStep = 1e-6;
  EXPECT_EQ(grid_cell(box.south_lat + kStep, config.center_lon, config)->y, 0);
  EXPECT_EQ(grid_cell(box.north_lat - kStep, config.center_lon, config)->y, config.grid_height - 1);
  EXPECT_EQ(grid_cell(config.center_lat, box.west_lon + kStep, config)->x, 0);
  EXPECT_FALSE(grid_cell(box.south_lat - kStep, config.center_lon, config));
  EXPECT_FALSE(grid_cell(config.center_lat, box.east_lon + kStep, config));
}

TEST(GridBox, CellsAgreeWithTheProjectionOfTheSimulator) {
  const EnvConfig config;
  const LocalPlane plane(config.center_lat, config.center_lon);
  for (const Cell want : {Cell{0, 0}, Cell{29, 29}, Cell{14, 15}, Cell{3, 27}}) {
    const PlanePoint p{(want.x + 0.5) * config.cell_m - 6000.0,
                       (want.y + 0.5) * config.cell_m - 6000.0};
    const auto got = grid_cell(plane.lat_of(p), plane.lon_of(p), config);
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, want);
    EXPECT_EQ(*got, project_to_grid(plane.lat_of(p), plane.lon_of(p), config));
  }
}

TEST(FacilityCsv, WrittenDegreesReadBackExactly) {
  for (const double degrees : {50.84670004999, -0.00000005, 4.1234567499999, 179.9999999}) {
    const double written = as_written(degrees);
    EXPECT_EQ(as_written(written), written);
    EXPECT_NEAR(written, degrees, 0.5e-7 + 1e-15);
  }
}

TEST(FacilityCsv, NamesThatCouldBreakALineAreQuoted) {
  PlacedFacility a;
  a.source.name = "Hopital, Site Nord";
  a.role = FacilityRole::kDepot;
  PlacedFacility b;
  b.source.name = "#1 Clinic";
  b.role = FacilityRole::kSpare;
  b.source.type = ObjectType::kNode;
  b.source.id = 12;
  b.shares_cell_with = "Hopital, Site Nord";
  const std::string csv = facility_csv({a, b}, {"made by a test"});
  EXPECT_NE(csv.find("# made by a test\nname,role,lat,lon\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"Hopital, Site Nord\",depot,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("# n12 shares its cell with 'Hopital, Site Nord'\n\"#1 Clinic\",spare,"),
            std::string::npos)
      << csv;
}

}  // namespace
}  // namespace uavmarl::osm
