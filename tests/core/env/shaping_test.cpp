// reward.shaping (core/env/RULES.md section 5a): the three distance rows of the table, or
// in their place F_i = gamma Phi_i(s') - Phi_i(s) with Phi_i = -(w_reduction + w_progress
// [holds]) d_i + w_proximity [holds none] max(0, 1 - d_i / proximity_cells).
#include <gtest/gtest.h>

#include <vector>

#include "tests/core/env/env_test_helpers.h"

namespace uavmarl::envtest {
namespace {

EnvConfig potential_config(int fleet, double gamma) {
  EnvConfig c = quiet_config(fleet);
  c.reward.shaping = Shaping::kPotential;
  c.reward.shaping_gamma = gamma;
  return c;
}

double row(const Env& env, RewardRow r) { return env.metrics().reward_by_row[row_index(r)]; }

TEST(PotentialShaping, AClosedCycleEarnsNothingWhenGammaIsOne) {
  for (const bool holding : {true, false}) {
    World w(potential_config(1, 1.0));
    w.env.inject_task(0, Urgency::kStandard);  // deadline 20: outlives the cycles
    if (holding) w.step({kStay});              // picked up at depot 0
    w.place(0, kOpen);
    const double before = row(w.env, RewardRow::kShaping);
    for (int cycle = 0; cycle < 3; ++cycle) {
      for (const int8_t a : {kNorth, kEast, kEast, kSouth, kWest, kWest}) w.step({a});
    }
    EXPECT_EQ(w.env.uavs()[0].cell, kOpen);
    EXPECT_NEAR(row(w.env, RewardRow::kShaping) - before, 0.0, 1e-12) << holding;
    EXPECT_EQ(row(w.env, RewardRow::kDistanceReduction), 0.0);
    EXPECT_EQ(row(w.env, RewardRow::kProgress), 0.0);
    EXPECT_EQ(row(w.env, RewardRow::kProximity), 0.0);
  }
}

TEST(PotentialShaping, TheTableFarmsTheSameCycle) {
  // The paper's table pays every move closer and charges nothing for a move away.
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.place(0, kOpen);
  for (const int8_t a : {kNorth, kEast, kEast, kSouth, kWest, kWest}) w.step({a});
  EXPECT_GT(row(w.env, RewardRow::kDistanceReduction) + row(w.env, RewardRow::kProgress), 1.0);
  EXPECT_EQ(row(w.env, RewardRow::kShaping), 0.0);
}

TEST(PotentialShaping, OneMoveCloserWithATask) {
  const double gamma = 0.99;
  World w(potential_config(1, gamma));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});  // pickup at depot 0, 5 cells south of clinic 0
  w.step({kNorth});
  // Phi(s) = -(0.3 + 0.5) 5, Phi(s') = -(0.3 + 0.5) 4; the move costs 0.001.
  const double shaping = gamma * (-0.8 * 4) - (-0.8 * 5);
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(shaping - 0.001));
}

TEST(PotentialShaping, ATerminalStateHasZeroPotential) {
  // Quota 1: the delivery ends the mission, so F = 0 - Phi(s) even though a pending task
  // would give the state after it a potential.
  for (const int quota : {1, 2}) {
    EnvConfig c = potential_config(1, 0.99);
    c.tasks_to_complete = quota;
    World w(c);
    w.env.inject_task(0, Urgency::kStandard);
    w.step({kStay});                           // pickup
    w.env.inject_task(0, Urgency::kStandard);  // pending at depot 0, 5 cells away
    w.place(0, {kClinic0.x, kClinic0.y - 1});
    const StepResult r = w.step({kNorth});  // delivery
    EXPECT_EQ(r.terminated, quota == 1);
    const double before = -0.8 * 1;
    const double after = quota == 1 ? 0.0 : -0.3 * 5 + 0.2 * (1.0 - 5.0 / 10.0);
    EXPECT_NEAR(w.env.step_reward_rows()[row_index(RewardRow::kShaping)], 0.99 * after - before,
                1e-12)
        << quota;
  }
}

TEST(PotentialShaping, TruncationKeepsThePotential) {
  EnvConfig c = potential_config(1, 0.99);
  c.max_steps = 3;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kNorth});
  const StepResult r = w.step({kNorth});
  ASSERT_TRUE(r.truncated);
  EXPECT_NEAR(w.env.step_reward_rows()[row_index(RewardRow::kShaping)],
              0.99 * (-0.8 * 3) - (-0.8 * 4), 1e-12);
}

TEST(PotentialShaping, TableModePaysTheTableRowsAndNoShaping) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kNorth});
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5));
  EXPECT_EQ(row(w.env, RewardRow::kShaping), 0.0);
}

}  // namespace
}  // namespace uavmarl::envtest
