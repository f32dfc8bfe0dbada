// core/osm/footprint.h: areas and area-weighted centroids on the grid's plane.
#include "core/osm/footprint.h"

#include <gtest/gtest.h>

namespace uavmarl::osm {
namespace {

Ring rectangle(double west, double south, double east, double north) {
  return {{west, south}, {east, south}, {east, north}, {west, north}, {west, south}};
}

TEST(Footprint, SquareHasItsAreaAndCentreEitherWayRound) {
  const Ring ring = rectangle(100, 200, 300, 600);
  const Footprint f = ring_footprint(ring);
  EXPECT_NEAR(f.area_m2, 200.0 * 400.0, 1e-6);
  EXPECT_NEAR(f.centroid.east_m, 200.0, 1e-9);
  EXPECT_NEAR(f.centroid.north_m, 400.0, 1e-9);
  const Ring clockwise(ring.rbegin(), ring.rend());
  EXPECT_NEAR(ring_footprint(clockwise).area_m2, f.area_m2, 1e-6);
}

// An L: a 300 x 100 bar along the bottom and a 100 x 200 bar up the left side. The
// centroid is where the mass is; the mean of the six vertices is elsewhere.
TEST(Footprint, CentroidIsAreaWeightedNotTheVertexMean) {
  const Ring l_shape = {{0, 0}, {300, 0}, {300, 100}, {100, 100}, {100, 300}, {0, 300}, {0, 0}};
  const Footprint f = ring_footprint(l_shape);
  EXPECT_NEAR(f.area_m2, 300.0 * 100.0 + 100.0 * 200.0, 1e-6);
  // Bars: (150, 50) of 30000 m2 and (50, 200) of 20000 m2.
  EXPECT_NEAR(f.centroid.east_m, (150.0 * 3 + 50.0 * 2) / 5, 1e-9);
  EXPECT_NEAR(f.centroid.north_m, (50.0 * 3 + 200.0 * 2) / 5, 1e-9);
  const Footprint mean = vertex_mean({l_shape});
  EXPECT_NEAR(mean.centroid.east_m, 800.0 / 6, 1e-9);
  EXPECT_GT(std::abs(mean.centroid.east_m - f.centroid.east_m), 10.0);
}

TEST(Footprint, SmallBuildingFarFromTheCentreKeepsItsArea) {
  const Ring far = rectangle(5e6, 5e6, 5e6 + 10, 5e6 + 20);
  EXPECT_NEAR(ring_footprint(far).area_m2, 200.0, 1e-6);
}

TEST(Footprint, MultipolygonSubtractsItsHoles) {
  const Ring outer = rectangle(0, 0, 600, 600);
  const Ring hole = rectangle(300, 300, 500, 500);
  const Footprint f = multipolygon_footprint({outer}, {hole});
  EXPECT_NEAR(f.area_m2, 360000.0 - 40000.0, 1e-6);
  EXPECT_NEAR(f.centroid.east_m, (300.0 * 360000 - 400.0 * 40000) / 320000, 1e-9);
  EXPECT_NEAR(f.centroid.north_m, f.centroid.east_m, 1e-9);
}

TEST(Footprint, TwoOuterRingsWeighByArea) {
  const Footprint f =
      multipolygon_footprint({rectangle(0, 0, 100, 100), rectangle(1000, 0, 1300, 100)}, {});
  EXPECT_NEAR(f.area_m2, 10000.0 + 30000.0, 1e-6);
  EXPECT_NEAR(f.centroid.east_m, (50.0 * 1 + 1150.0 * 3) / 4, 1e-9);
}

TEST(Footprint, DegenerateOutlinesFallBackToTheirVerticesWithNoArea) {
  const Ring line = {{0, 0}, {100, 0}, {200, 0}, {0, 0}};
  const Footprint f = ring_footprint(line);
  EXPECT_EQ(f.area_m2, 0.0);
  EXPECT_NEAR(f.centroid.east_m, 100.0, 1e-9);
  const Footprint hole_only = multipolygon_footprint({}, {rectangle(0, 0, 10, 10)});
  EXPECT_EQ(hole_only.area_m2, 0.0);
  EXPECT_NEAR(hole_only.centroid.east_m, 5.0, 1e-9);
}

}  // namespace
}  // namespace uavmarl::osm
