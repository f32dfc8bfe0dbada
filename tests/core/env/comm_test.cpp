// core/env/RULES.md section 4, phase 7 (communication): range on cell centres, sightings and
// their age, relay over connected components, the comm_contacts metric.
#include <gtest/gtest.h>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::quiet_config;
using envtest::World;

EnvConfig comm_config(int fleet, double range_m = 400.0, bool relay = false) {
  EnvConfig c = quiet_config(fleet);
  c.comm_range_m = range_m;
  c.comm_relay = relay;
  return c;
}

TEST(Comm, AtResetEveryUavKnowsEveryPosition) {
  World w(comm_config(4));
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(w.env.sighting(i, j).cell, w.env.uavs()[j].cell);
      EXPECT_EQ(w.env.sighting(i, j).step, 0);
    }
  }
}

TEST(Comm, AdjacentCellsAt400mAreInRange) {
  World w(comm_config(2));
  w.place(0, {12, 12});
  w.place(1, {13, 12});  // 400 m between cell centres
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).cell, (Cell{13, 12}));
  EXPECT_EQ(w.env.sighting(0, 1).step, 1);
  EXPECT_EQ(w.env.sighting(1, 0).cell, (Cell{12, 12}));
  EXPECT_EQ(w.env.sighting(1, 0).step, 1);
  EXPECT_EQ(w.env.metrics().comm_contacts, 1);
  w.place(1, {12, 11});  // vertical neighbour
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).cell, (Cell{12, 11}));
  EXPECT_EQ(w.env.sighting(0, 1).step, 2);
}

TEST(Comm, SameCellIsInRange) {
  World w(comm_config(2));
  w.place(0, {12, 12});
  w.place(1, {12, 12});
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).step, 1);
  EXPECT_EQ(w.env.metrics().comm_contacts, 1);
}

TEST(Comm, DiagonalAt565mIsOutOfRange) {
  World w(comm_config(2));
  const Cell home1 = w.env.uavs()[1].cell;  // depot 1, known at reset
  w.place(0, {12, 12});
  w.place(1, {13, 13});  // 400 * sqrt(2) = 565.7 m
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).cell, home1);
  EXPECT_EQ(w.env.sighting(0, 1).step, 0);
  EXPECT_EQ(w.env.metrics().comm_contacts, 0);
  w.place(1, {14, 12});  // 800 m
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).step, 0);
}

TEST(Comm, RangeIsConfigurable) {
  World w(comm_config(2, 566.0));  // just above 565.7 m: the diagonal is in range
  w.place(0, {12, 12});
  w.place(1, {13, 13});
  w.step({kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).cell, (Cell{13, 13}));
  EXPECT_EQ(w.env.metrics().comm_contacts, 1);
  World far(comm_config(2, 1200.0));  // 3 cells, Euclidean
  far.place(0, {12, 12});
  far.place(1, {15, 12});
  far.step({kStay, kStay});
  EXPECT_EQ(far.env.sighting(0, 1).step, 1);
  far.place(1, {14, 15});  // sqrt(4 + 9) = 3.6 cells > 3
  far.step({kStay, kStay});
  EXPECT_EQ(far.env.sighting(0, 1).step, 1);
  EXPECT_EQ(far.env.sighting(0, 1).cell, (Cell{15, 12}));
}

TEST(Comm, SightingKeepsLastContactAndItsTime) {
  World w(comm_config(2));
  w.place(0, {12, 12});
  w.place(1, {13, 12});
  w.step({kStay, kStay});  // t = 1: contact
  w.step({kStay, kEast});  // t = 2: UAV 1 moves to (14,12), out of range
  w.step({kStay, kNorth});
  EXPECT_EQ(w.env.sighting(0, 1).cell, (Cell{13, 12}));
  EXPECT_EQ(w.env.sighting(0, 1).step, 1);
  // In the observation: dx, dy to the last-known cell, age (t - t_seen) / max_steps.
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[5], 1.0f / 30.0f);
  EXPECT_FLOAT_EQ(obs[6], 0.0f);
  EXPECT_FLOAT_EQ(obs[7], (3.0f - 1.0f) / 200.0f);
}

TEST(Comm, WithoutRelayKnowledgeDoesNotHopAlongAChain) {
  World w(comm_config(3));
  const Cell home2 = w.env.uavs()[2].cell;
  w.place(0, {10, 12});
  w.place(1, {11, 12});
  w.place(2, {12, 12});
  w.step({kStay, kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 1).step, 1);
  EXPECT_EQ(w.env.sighting(1, 2).step, 1);
  EXPECT_EQ(w.env.sighting(0, 2).cell, home2);  // 800 m apart, no hop
  EXPECT_EQ(w.env.sighting(0, 2).step, 0);
  EXPECT_EQ(w.env.sighting(2, 0).step, 0);
}

TEST(Comm, RelaySpreadsAlongAChainOfThree) {
  World w(comm_config(3, 400.0, /*relay=*/true));
  w.place(0, {10, 12});
  w.place(1, {11, 12});
  w.place(2, {12, 12});
  w.step({kStay, kStay, kStay});
  EXPECT_EQ(w.env.sighting(0, 2).cell, (Cell{12, 12}));
  EXPECT_EQ(w.env.sighting(0, 2).step, 1);
  EXPECT_EQ(w.env.sighting(2, 0).cell, (Cell{10, 12}));
  EXPECT_EQ(w.env.sighting(2, 0).step, 1);
  // Direct contacts only, relay or not.
  EXPECT_EQ(w.env.metrics().comm_contacts, 2);
}

TEST(Comm, RelayPassesTheFreshestSightingOfAnOutsider) {
  World w(comm_config(4, 400.0, /*relay=*/true));
  w.place(0, {10, 12});
  w.place(1, {20, 5});
  w.place(2, {2, 28});
  w.place(3, {11, 12});  // next to UAV 0
  w.step({kStay, kStay, kStay, kStay});
  ASSERT_EQ(w.env.sighting(0, 3).step, 1);
  ASSERT_EQ(w.env.sighting(1, 3).step, 0);
  // t = 2: UAV 3 leaves; UAVs 0, 1, 2 form a chain that UAV 3 is not part of.
  w.place(3, {28, 28});
  w.place(1, {10, 13});
  w.place(2, {10, 14});
  w.step({kStay, kStay, kStay, kStay});
  // UAV 2 never met UAV 3 but learns UAV 0's sighting of it (t = 1).
  EXPECT_EQ(w.env.sighting(2, 3).cell, (Cell{11, 12}));
  EXPECT_EQ(w.env.sighting(2, 3).step, 1);
  EXPECT_EQ(w.env.sighting(1, 3).step, 1);
  EXPECT_EQ(w.env.sighting(3, 2).step, 0);  // and UAV 3 learned nothing
}

TEST(Comm, ContactsCountEveryPairInRangeEveryStep) {
  World w(comm_config(3));
  w.place(0, {10, 12});
  w.place(1, {11, 12});
  w.place(2, {12, 12});
  for (int k = 0; k < 3; ++k) w.step({kStay, kStay, kStay});
  EXPECT_EQ(w.env.metrics().comm_contacts, 6);  // pairs (0,1), (1,2) x 3 steps
  w.place(2, {11, 12});                         // all three pairwise in range
  w.step({kStay, kStay, kStay});
  EXPECT_EQ(w.env.metrics().comm_contacts, 9);
}

TEST(Comm, SightingsUsePostMovePositions) {
  World w(comm_config(2));
  w.place(0, {10, 12});
  w.place(1, {12, 12});  // 800 m before the moves
  w.step({kEast, kStay});
  EXPECT_EQ(w.env.sighting(1, 0).cell, (Cell{11, 12}));
  EXPECT_EQ(w.env.sighting(1, 0).step, 1);
}

TEST(Comm, DefaultFleetAtItsHomesTalksWithinEachDepot) {
  World w(comm_config(8));
  w.step_all(kStay);
  // 4 UAVs on each depot: 6 pairs each.
  EXPECT_EQ(w.env.metrics().comm_contacts, 12);
  EXPECT_EQ(w.env.sighting(0, 2).step, 1);  // both on depot 0
  EXPECT_EQ(w.env.sighting(0, 1).step, 0);  // depots 0 and 1 are far apart
}

}  // namespace
}  // namespace uavmarl
