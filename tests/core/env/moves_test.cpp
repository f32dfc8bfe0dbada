// core/env/RULES.md section 2 (UAVs): action directions, off-grid moves, energy, grounding.
#include <gtest/gtest.h>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kDepot0;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

struct Direction {
  int8_t action;
  Cell expected;
};

TEST(Moves, EachActionMovesInItsDirection) {
  // 0 stay, 1 north (y+1), 2 south (y-1), 3 east (x+1), 4 west (x-1).
  const Direction cases[] = {{kStay, {12, 12}},
                             {kNorth, {12, 13}},
                             {kSouth, {12, 11}},
                             {kEast, {13, 12}},
                             {kWest, {11, 12}}};
  for (const auto& c : cases) {
    World w(quiet_config(1));
    w.place(0, kOpen);
    w.step({c.action});
    EXPECT_EQ(w.env.uavs()[0].cell, c.expected) << "action " << int(c.action);
  }
}

TEST(Moves, ActionEnumValuesMatchTheSpec) {
  EXPECT_EQ(kStay, 0);
  EXPECT_EQ(kNorth, 1);
  EXPECT_EQ(kSouth, 2);
  EXPECT_EQ(kEast, 3);
  EXPECT_EQ(kWest, 4);
  EXPECT_EQ(kActionCount, 5);
}

TEST(Moves, OffGridMoveIsAStayWithoutEnergyCost) {
  struct Edge {
    Cell at;
    int8_t action;
  };
  const Edge edges[] = {{{0, 12}, kWest},   {{29, 12}, kEast}, {{12, 0}, kSouth},
                        {{12, 29}, kNorth}, {{0, 0}, kSouth},  {{29, 29}, kEast}};
  for (const auto& e : edges) {
    World w(quiet_config(1));
    w.place(0, e.at);
    w.step({e.action});
    const Uav& u = w.env.uavs()[0];
    EXPECT_EQ(u.cell, e.at);
    EXPECT_DOUBLE_EQ(u.battery_wh, 500.0);
    EXPECT_DOUBLE_EQ(w.env.metrics().energy_wh, 0.0);
    EXPECT_DOUBLE_EQ(w.env.metrics().distance_km, 0.0);
    // It counts as a stay: the idle penalty off a depot, no movement cost.
    EXPECT_FLOAT_EQ(w.rewards[0], -0.01f);
  }
}

TEST(Moves, OffGridMoveOnADepotCountsAsStayAndRefills) {
  World w(quiet_config(1), {{0, 5}, envtest::kDepot1});
  w.place(0, {0, 5}, 2);
  w.step({kWest});
  EXPECT_EQ(w.env.uavs()[0].cell, (Cell{0, 5}));
  EXPECT_EQ(w.env.uavs()[0].payload, 5);  // refill needs a stay: this was one
  EXPECT_FLOAT_EQ(w.rewards[0], 1.0f);    // refill, no idle penalty on a depot
}

TEST(Moves, EachMoveCostsMoveWh) {
  World w(quiet_config(1));
  w.place(0, kOpen);
  w.step({kEast});
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 500.0 - 0.8);
  w.step({kNorth});
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 500.0 - 0.8 - 0.8);
  EXPECT_DOUBLE_EQ(w.env.metrics().energy_wh, 1.6);
  EXPECT_DOUBLE_EQ(w.env.metrics().distance_km, 0.8);
}

TEST(Moves, MoveWhIsConfigurable) {
  EnvConfig c = quiet_config(1);
  c.move_wh = 2.5;
  World w(c);
  w.place(0, kOpen);
  w.step({kWest});
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 497.5);
}

TEST(Moves, GroundedWhenBatteryCannotPayForAMoveAndActionsIgnoredAfterwards) {
  World w(quiet_config(2));  // UAV 1 keeps flying so the episode does not end
  w.place(0, kOpen);
  w.uav(0).battery_wh = 1.6;  // exactly two moves
  w.step({kEast, kStay});
  EXPECT_FALSE(w.env.uavs()[0].grounded);
  w.step({kEast, kStay});
  EXPECT_EQ(w.env.uavs()[0].cell, (Cell{14, 12}));
  EXPECT_TRUE(w.env.uavs()[0].grounded);
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 0.0);
  for (int8_t a : {kNorth, kSouth, kEast, kWest, kEast}) {
    w.step({a, kStay});
    EXPECT_EQ(w.env.uavs()[0].cell, (Cell{14, 12}));
    EXPECT_TRUE(w.env.uavs()[0].grounded);
    EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 0.0);
    EXPECT_FLOAT_EQ(w.rewards[0], -0.01f);  // it stays, off a depot
  }
  EXPECT_DOUBLE_EQ(w.env.metrics().distance_km, 0.8);
  EXPECT_FALSE(w.env.done());
}

TEST(Moves, BatteryBelowOneMoveAfterAMoveGrounds) {
  World w(quiet_config(2));
  w.place(0, kOpen);
  w.place(1, {20, 12});
  w.uav(0).battery_wh = 1.0;  // 0.2 Wh left after a move: cannot pay the next
  w.uav(1).battery_wh = 0.8;  // exactly one move
  w.step({kNorth, kNorth});
  EXPECT_TRUE(w.env.uavs()[0].grounded);
  EXPECT_TRUE(w.env.uavs()[1].grounded);
  EXPECT_NEAR(w.env.uavs()[0].battery_wh, 0.2, 1e-12);
  EXPECT_EQ(w.env.uavs()[0].cell, (Cell{12, 13}));
  EXPECT_EQ(w.env.uavs()[1].cell, (Cell{20, 13}));
}

TEST(Moves, ZeroBatteryAtResetIsGrounded) {
  EnvConfig c = quiet_config(1);
  c.battery_wh = 0.5;
  World w(c);
  EXPECT_TRUE(w.env.uavs()[0].grounded);
  const Cell home = w.env.uavs()[0].cell;
  w.step({kNorth});
  EXPECT_EQ(w.env.uavs()[0].cell, home);
}

// 500 Wh at 0.8 Wh a move pays for exactly 625 moves.
TEST(Moves, FullBatteryPaysForBatteryOverMoveWhMoves) {
  EnvConfig c = quiet_config(1);
  c.max_steps = 700;
  World w(c);
  w.place(0, kOpen);
  int moves = 0;
  for (int t = 0; t < 700 && !w.env.uavs()[0].grounded; ++t) {
    w.step({t % 2 == 0 ? kEast : kWest});
    ++moves;
  }
  // 624 subtractions of 0.8 from 500 leave 0.79999999999505 Wh: a comparison with no
  // tolerance grounds the UAV one move early (env.cpp did, before set_grounded_if_empty
  // allowed for the drift).
  EXPECT_EQ(moves, 625);
  EXPECT_GE(w.env.uavs()[0].battery_wh, 0.0);
  EXPECT_NEAR(w.env.uavs()[0].battery_wh, 0.0, 1e-6);
}

TEST(Moves, GroundedUavOnItsTargetStillDelivers) {
  World w(quiet_config(1));
  ASSERT_EQ(w.env.inject_task(0, Urgency::kStandard), 0);
  w.step({kStay});  // picks up at depot 0 (where UAV 0 starts)
  ASSERT_EQ(w.env.uavs()[0].task_id, 0);
  w.uav(0).battery_wh = 4.2;  // after 5 moves 0.2 Wh: grounded by the last one
  for (int k = 0; k < 4; ++k) w.step({kNorth});
  EXPECT_FALSE(w.env.uavs()[0].grounded);
  w.step({kNorth});  // lands on clinic 0, grounded by this move, then service
  EXPECT_EQ(w.env.uavs()[0].cell, kClinic0);
  EXPECT_TRUE(w.env.uavs()[0].grounded);
  EXPECT_EQ(w.env.metrics().delivered, 1);
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  EXPECT_GE(w.env.uavs()[0].battery_wh, 0.0);
}

TEST(Moves, GroundedUavHoldingATaskAwayFromItsTargetNeverDelivers) {
  World w(quiet_config(2));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});
  ASSERT_EQ(w.env.uavs()[0].task_id, 0);
  w.uav(0).battery_wh = 0.8;
  w.step({kNorth, kStay});  // (5,6), grounded
  ASSERT_TRUE(w.env.uavs()[0].grounded);
  for (int k = 0; k < 10; ++k) w.step({kNorth, kStay});
  EXPECT_EQ(w.env.uavs()[0].cell, (Cell{5, 6}));
  EXPECT_EQ(w.env.metrics().delivered, 0);
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
}

TEST(Moves, SeveralUavsMayShareACell) {
  World w(quiet_config(3));
  for (int i = 0; i < 3; ++i) w.place(i, kOpen);
  w.step({kEast, kEast, kEast});
  for (int i = 0; i < 3; ++i) EXPECT_EQ(w.env.uavs()[i].cell, (Cell{13, 12}));
}

TEST(Moves, ActionOutOfRangeIsRejected) {
  World w(quiet_config(1));
  EXPECT_THROW(w.step({int8_t{5}}), std::invalid_argument);
}

TEST(Moves, WrongNumberOfActionsIsRejected) {
  World w(quiet_config(2));
  EXPECT_THROW(w.step({kStay}), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl
