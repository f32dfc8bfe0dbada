// core/env/RULES.md section 4, phase 4 (deadlines) and the violation/mortality rows of
// section 5: pending expiry, held tasks going late once, deaths, penalty attribution.
#include <gtest/gtest.h>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::quiet_config;
using envtest::World;

// N UAVs parked on depot 1 (no idle penalty, no refill, no pickup of depot-0 tasks, and
// 38 cells from depot 0, beyond the proximity radius): their rewards are the penalties only.
World parked(int n) {
  World w(quiet_config(n));
  for (int i = 0; i < n; ++i) w.place(i, kDepot1);
  return w;
}

TEST(Deadlines, PendingTaskExpiresWhenTPassesItsDeadline) {
  World w = parked(1);
  const int id = w.env.inject_task(0, Urgency::kCritical);  // t = 0, deadline 5
  ASSERT_EQ(w.task(id)->deadline_step, 5);
  for (int t = 1; t <= 5; ++t) {
    w.step({kStay});
    ASSERT_NE(w.task(id), nullptr) << "t = " << t;  // t <= deadline: still pending
    EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
  }
  w.step({kStay});  // t = 6 > 5
  EXPECT_EQ(w.task(id), nullptr);
  EXPECT_EQ(w.env.metrics().expired, 1);
  EXPECT_EQ(w.env.metrics().deaths, 1);
  EXPECT_FLOAT_EQ(w.rewards[0], -15.0f - 20.0f);
  w.step({kStay});
  EXPECT_EQ(w.env.metrics().expired, 1);  // once
  EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
}

TEST(Deadlines, PendingViolationIsSplitEquallyOverAllUavs) {
  World w = parked(4);
  w.env.inject_task(0, Urgency::kCritical);  // expires at t = 6
  w.env.inject_task(0, Urgency::kStandard);  // expires at t = 21
  for (int t = 1; t <= 6; ++t) w.step_all(kStay);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(w.rewards[i], -35.0f / 4.0f) << "UAV " << i;
  while (w.env.step_count() < 21) w.step_all(kStay);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(w.rewards[i], -15.0f / 4.0f) << "UAV " << i;
  EXPECT_EQ(w.env.metrics().expired, 2);
  EXPECT_EQ(w.env.metrics().deaths, 1);  // only the critical one
}

TEST(Deadlines, UrgentAndStandardExpiriesKillNobody) {
  World w = parked(2);
  w.env.inject_task(0, Urgency::kUrgent);    // expires at t = 11
  w.env.inject_task(0, Urgency::kStandard);  // expires at t = 21
  for (int t = 1; t <= 10; ++t) w.step_all(kStay);
  EXPECT_EQ(w.env.metrics().expired, 0);
  w.step_all(kStay);
  EXPECT_EQ(w.env.metrics().expired, 1);
  EXPECT_FLOAT_EQ(w.rewards[0], -7.5f);
  EXPECT_FLOAT_EQ(w.rewards[1], -7.5f);
  while (w.env.step_count() < 21) w.step_all(kStay);
  EXPECT_EQ(w.env.metrics().expired, 2);
  EXPECT_EQ(w.env.metrics().deaths, 0);
}

TEST(Deadlines, HeldTaskGoesLateOnceToItsHolderAndCanStillBeDelivered) {
  World w(quiet_config(2));
  w.place(1, kDepot1);
  const int id = w.env.inject_task(0, Urgency::kCritical);  // deadline 5
  w.step({kStay, kStay});                                   // t = 1: UAV 0 picks it up on depot 0
  ASSERT_EQ(w.env.uavs()[0].task_id, id);
  w.step({kEast, kStay});  // t = 2: (6,5), away from clinic 0: movement cost only
  EXPECT_FLOAT_EQ(w.rewards[0], -0.001f);
  for (int t = 3; t <= 5; ++t) {
    w.step({kStay, kStay});
    EXPECT_FLOAT_EQ(w.rewards[0], -0.01f);  // idle off a depot
    EXPECT_FALSE(w.task(id)->late);
  }
  w.step({kStay, kStay});  // t = 6 > 5: goes late
  ASSERT_NE(w.task(id), nullptr);
  EXPECT_TRUE(w.task(id)->late);
  EXPECT_EQ(w.task(id)->holder, 0);
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.01 - 15.0 - 20.0));
  EXPECT_FLOAT_EQ(w.rewards[1], 0.0f);  // a held task's penalty is the holder's alone
  EXPECT_EQ(w.env.metrics().deaths, 1);
  EXPECT_EQ(w.env.metrics().expired, 0);
  w.step({kStay, kStay});  // t = 7: once only
  EXPECT_FLOAT_EQ(w.rewards[0], -0.01f);
  EXPECT_EQ(w.env.metrics().deaths, 1);
  for (int k = 0; k < 5; ++k) w.step({kNorth, kStay});  // to (6,10)
  w.step({kWest, kStay});                               // onto clinic 0 (5,10)
  EXPECT_EQ(w.env.uavs()[0].cell, kClinic0);
  EXPECT_EQ(w.env.metrics().delivered, 1);
  EXPECT_EQ(w.env.metrics().delivered_late, 1);
  EXPECT_EQ(w.env.metrics().deaths, 1);
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5 + 50.0));
}

TEST(Deadlines, HeldUrgentTaskGoingLateCostsTheViolationOnly) {
  World w(quiet_config(2));
  w.place(1, kDepot1);
  w.env.inject_task(0, Urgency::kUrgent);  // deadline 10
  w.step({kStay, kStay});                  // pickup
  w.step({kStay, kStay});                  // t = 2: refill (payload 4 < 5)
  EXPECT_FLOAT_EQ(w.rewards[0], 1.0f);
  for (int t = 3; t <= 10; ++t) w.step({kStay, kStay});  // the holder waits on the depot
  EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
  w.step({kStay, kStay});  // t = 11 > 10
  EXPECT_FLOAT_EQ(w.rewards[0], -15.0f);
  EXPECT_FLOAT_EQ(w.rewards[1], 0.0f);
  EXPECT_EQ(w.env.metrics().deaths, 0);
  EXPECT_TRUE(w.task(0)->late);
}

TEST(Deadlines, CriticalDeliveredOneStepLateGoesLateFirst) {
  // Clinic 0 is 5 cells from depot 0 and a critical deadline is 5 steps: picked up at
  // t = 1, it lands at t = 6 = deadline + 1. Deadlines are checked before service (the
  // 2026-12-16 correction of section 4), so the task goes late first: violation and
  // mortality charged to the holder, the patient dies, then the late delivery.
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kCritical);
  w.step({kStay});
  for (int k = 0; k < 5; ++k) w.step({kNorth});
  EXPECT_EQ(w.env.step_count(), 6);
  EXPECT_EQ(w.env.metrics().delivered_late, 1);
  EXPECT_EQ(w.env.metrics().deaths, 1);
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5 - 15.0 - 20.0 + 50.0));
}

TEST(Deadlines, OneStepLateIsPenalisedLikeTwoStepsLate) {
  // Every late task is penalised exactly once, whatever step it lands at.
  for (const int extra_steps : {0, 1}) {
    World w(quiet_config(1));
    w.env.inject_task(0, Urgency::kCritical);
    w.step({kStay});
    for (int k = 0; k < extra_steps; ++k) w.step({kStay});
    double total = 0;
    for (int k = 0; k < 5; ++k) {
      w.step({kNorth});
      total += w.rewards[0];
    }
    EXPECT_EQ(w.env.metrics().delivered_late, 1) << extra_steps;
    EXPECT_EQ(w.env.metrics().deaths, 1) << extra_steps;
    EXPECT_NEAR(w.env.metrics().reward_by_row[row_index(RewardRow::kViolation)], -15.0, 1e-12);
    EXPECT_NEAR(w.env.metrics().reward_by_row[row_index(RewardRow::kMortality)], -20.0, 1e-12);
    EXPECT_NEAR(total, 5 * (-0.001 + 0.3 + 0.5) - 35.0 + 50.0, 1e-4) << extra_steps;
  }
}

TEST(Deadlines, RestockExpiryPenalisesButKillsNobody) {
  World w = parked(2);
  const int id = w.env.inject_task(0, Urgency::kUrgent, /*restock=*/true);
  ASSERT_TRUE(w.task(id)->restock);
  for (int t = 1; t <= 11; ++t) w.step_all(kStay);
  EXPECT_EQ(w.task(id), nullptr);
  EXPECT_EQ(w.env.metrics().expired, 1);
  EXPECT_EQ(w.env.metrics().deaths, 0);
  EXPECT_FLOAT_EQ(w.rewards[0], -7.5f);
}

TEST(Deadlines, CriticalRestockHasNoPatientToLose) {
  // Restocks are standard or urgent in play; even a critical one (test hook) kills nobody.
  World w = parked(1);
  w.env.inject_task(0, Urgency::kCritical, /*restock=*/true);
  for (int t = 1; t <= 6; ++t) w.step({kStay});
  EXPECT_EQ(w.env.metrics().expired, 1);
  EXPECT_EQ(w.env.metrics().deaths, 0);
}

TEST(Deadlines, DeadlinePerClassIsConfigurable) {
  EnvConfig c = quiet_config(1);
  c.deadline_steps = {10, 20, 50};  // the paper-table preset
  World w(c);
  w.place(0, kDepot1);
  EXPECT_EQ(w.task(w.env.inject_task(0, Urgency::kCritical))->deadline_step, 10);
  EXPECT_EQ(w.task(w.env.inject_task(0, Urgency::kUrgent))->deadline_step, 20);
  EXPECT_EQ(w.task(w.env.inject_task(0, Urgency::kStandard))->deadline_step, 50);
  w.step({kStay});
  EXPECT_EQ(w.task(w.env.inject_task(0, Urgency::kCritical))->deadline_step, 11);
}

}  // namespace
}  // namespace uavmarl
