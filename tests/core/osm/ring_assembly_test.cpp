// core/osm/ring_assembly.h: a multipolygon's member ways joined into rings.
#include "core/osm/ring_assembly.h"

#include <gtest/gtest.h>

namespace uavmarl::osm {
namespace {

TEST(RingAssembly, JoinsWaysThatMeetEndToEndReversingWhereNeeded) {
  // A square 1-2-3-4 drawn as 1-2-3 and 1-4-3 (the second runs the other way).
  const std::vector<NodeIds> rings = assemble_rings({{1, 2, 3}, {1, 4, 3}});
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(rings[0], (NodeIds{1, 2, 3, 4, 1}));
}

TEST(RingAssembly, KeepsSeparateRingsApartInTheOrderGiven) {
  const std::vector<NodeIds> rings = assemble_rings({{10, 11, 12, 10}, {1, 2}, {2, 3, 1}, {}});
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_EQ(rings[0], (NodeIds{10, 11, 12, 10}));
  EXPECT_EQ(rings[1], (NodeIds{1, 2, 3, 1}));
}

TEST(RingAssembly, AChainThatCannotCloseIsReturnedAsItIs) {
  const std::vector<NodeIds> rings = assemble_rings({{1, 2, 3}, {3, 4}});
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(rings[0], (NodeIds{1, 2, 3, 4}));
}

}  // namespace
}  // namespace uavmarl::osm
