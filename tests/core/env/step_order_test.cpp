// core/env/RULES.md section 4: the phases of one step, in order. Each test builds a situation
// whose outcome depends on the order of two phases.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

// One depot and one clinic: every task is sourced at depot 0.
World single_depot(EnvConfig c) { return World(c, {kDepot0}, {kClinic0}); }

TEST(StepOrder, TimeCountsCompletedSteps) {
  World w(quiet_config(1));
  EXPECT_EQ(w.env.step_count(), 0);
  w.step({kStay});
  EXPECT_EQ(w.env.step_count(), 1);
  EXPECT_EQ(w.env.metrics().steps, 1);
  w.step({kStay});
  EXPECT_EQ(w.env.step_count(), 2);
}

TEST(StepOrder, TaskArrivingThisStepIsNotPickedUpThisStep) {
  EnvConfig c = quiet_config(1);
  c.arrival_rate = 1.0;
  World w = single_depot(c);  // UAV 0 sits on depot 0
  w.step({kStay});
  ASSERT_EQ(w.env.active_tasks().size(), 1u);
  EXPECT_EQ(w.env.active_tasks()[0].created_step, 1);
  EXPECT_EQ(w.env.active_tasks()[0].holder, -1);  // arrival (6) came after service (3)
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  // ...but rewards (8) see it: proximity at distance 0.
  EXPECT_FLOAT_EQ(w.rewards[0], 0.2f);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
}

TEST(StepOrder, ServiceUsesThePostMoveCell) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kNorth});  // leaves depot 0 before service: no pickup
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  w.place(0, {5, 4});
  w.step({kNorth});  // arrives on depot 0, then service: pickup
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
}

TEST(StepOrder, RefillComesBeforePickupForAStayingUav) {
  World w(quiet_config(1));
  w.uav(0).payload = 0;
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
  EXPECT_EQ(w.env.uavs()[0].payload, 4);
  EXPECT_FLOAT_EQ(w.rewards[0], 1.0f + 5.0f);
}

TEST(StepOrder, PendingTaskExpiresBeforeItCanBePickedUpLate) {
  // Deadlines (4) are checked before service (3): at t = deadline + 1 a pending task has
  // expired before the UAV that reaches its depot could take it.
  World w(quiet_config(2));
  w.place(0, kOpen);  // 14 cells from depot 0: no proximity
  w.place(1, kDepot1);
  const int id = w.env.inject_task(0, Urgency::kCritical);  // deadline 5
  for (int t = 1; t <= 5; ++t) w.step({kStay, kStay});
  ASSERT_NE(w.task(id), nullptr);
  w.place(0, {5, 4});
  w.step({kNorth, kStay});  // t = 6
  EXPECT_EQ(w.task(id), nullptr);
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  EXPECT_EQ(w.env.metrics().expired, 1);
  EXPECT_EQ(w.env.metrics().pickups, 0);
  EXPECT_EQ(w.env.metrics().deaths, 1);
  // move, distance reduction (1 -> 0), and half of the violation and mortality each.
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + (-15 - 20) / 2.0));
  EXPECT_FLOAT_EQ(w.rewards[1], static_cast<float>((-15 - 20) / 2.0));
}

TEST(StepOrder, PendingTaskCanBePickedUpAtItsDeadline) {
  World w(quiet_config(2));
  w.place(0, kOpen);
  w.place(1, kDepot1);
  const int id = w.env.inject_task(0, Urgency::kCritical);  // deadline 5
  for (int t = 1; t <= 4; ++t) w.step({kStay, kStay});
  w.place(0, {5, 4});
  w.step({kNorth, kStay});  // t = 5 = deadline
  ASSERT_NE(w.task(id), nullptr);
  EXPECT_EQ(w.task(id)->holder, 0);
  EXPECT_FALSE(w.task(id)->late);
}

TEST(StepOrder, DeadlinesComeBeforeInventories) {
  EnvConfig c = quiet_config(1);
  c.consumption = 0.1;
  World w(c);
  w.place(0, kDepot1);
  w.env.inject_task(0, Urgency::kCritical);  // its patient waits at clinic 0 until t = 5
  double expected = 10.0;
  for (int t = 1; t <= 6; ++t) {
    w.step({kStay});
    const int waiting = t <= 5 ? 1 : 0;  // at t = 6 phase 4 removed it before phase 5
    expected = std::max(0.0, expected - 0.1 * (1.0 + waiting / 10.0));
    EXPECT_DOUBLE_EQ(w.env.inventory(0), expected) << "t = " << t;
  }
}

TEST(StepOrder, ServiceComesBeforeInventories) {
  EnvConfig c = quiet_config(1);
  c.consumption = 0.1;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  double expected = 10.0;
  w.step({kStay});  // pickup: the patient still waits
  expected = std::max(0.0, expected - 0.1 * (1.0 + 1 / 10.0));
  for (int k = 0; k < 4; ++k) {
    w.step({kNorth});
    expected = std::max(0.0, expected - 0.1 * (1.0 + 1 / 10.0));
  }
  EXPECT_DOUBLE_EQ(w.env.inventory(0), expected);
  w.step({kNorth});  // delivered in phase 3: +1 unit, and no patient waits in phase 5
  ASSERT_EQ(w.env.metrics().delivered, 1);
  expected = std::max(0.0, expected + 1.0 - 0.1 * (1.0 + 0 / 10.0));
  EXPECT_DOUBLE_EQ(w.env.inventory(0), expected);
}

TEST(StepOrder, ArrivalsComeAfterInventories) {
  EnvConfig c = quiet_config(1);
  c.consumption = 0.1;
  c.arrival_rate = 1.0;
  World w = single_depot(c);
  w.place(0, kOpen);
  w.step({kStay});  // the arrival of t = 1 is not yet waiting when consumption runs
  EXPECT_DOUBLE_EQ(w.env.inventory(0), std::max(0.0, 10.0 - 0.1 * (1.0 + 0 / 10.0)));
  const double after1 = w.env.inventory(0);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.inventory(0), std::max(0.0, after1 - 0.1 * (1.0 + 1 / 10.0)));
}

TEST(StepOrder, RestockRaisedBeforeTheArrivalTakesTheLastSlot) {
  EnvConfig c = quiet_config(1);
  c.arrival_rate = 1.0;
  c.max_active = 1;
  World w = single_depot(c);
  w.place(0, kOpen);
  w.env.set_inventory(0, 1.0);
  w.step({kStay});
  ASSERT_EQ(w.env.active_tasks().size(), 1u);
  EXPECT_TRUE(w.env.active_tasks()[0].restock);
  EXPECT_EQ(w.env.metrics().tasks_dropped, 1);
}

TEST(StepOrder, CommunicationUsesThisStepsPositionsAndTime) {
  World w(quiet_config(2));
  w.place(0, {10, 12});
  w.place(1, {12, 12});
  w.step({kEast, kStay});
  EXPECT_EQ(w.env.sighting(1, 0).cell, (Cell{11, 12}));
  EXPECT_EQ(w.env.sighting(1, 0).step, 1);
}

TEST(StepOrder, FinalStepStillPaysItsRewards) {
  EnvConfig c = quiet_config(1);
  c.tasks_to_complete = 1;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  for (int k = 0; k < 4; ++k) w.step({kNorth});
  const StepResult r = w.step({kNorth});
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
  // delivery at t = 6 of a standard task created at 0: 50 + 5 * 14 / 20, plus the move.
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5 + 50 + 5 * 14.0 / 20));
}

TEST(StepOrder, ObservationReflectsThePostStepState) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kUrgent);  // deadline 10
  w.step({kStay});                         // t = 1: pickup
  const auto obs = w.observation(0);
  ASSERT_EQ(obs.size(), 27u);
  EXPECT_FLOAT_EQ(obs[0], 5.0f / 30);
  EXPECT_FLOAT_EQ(obs[2], 4.0f / 5);  // payload after the pickup
  EXPECT_FLOAT_EQ(obs[3], 1.0f);      // holds a task
  EXPECT_FLOAT_EQ(obs[4], static_cast<float>((500.0 - 0.8) / 500.0));
  EXPECT_FLOAT_EQ(obs[5], 0.0f);  // no pending task left
  // Held task: clinic 0 at dy = +5, remaining (10 - 1) / 20, urgent.
  EXPECT_FLOAT_EQ(obs[14], 0.0f);
  EXPECT_FLOAT_EQ(obs[15], 5.0f / 30);
  EXPECT_FLOAT_EQ(obs[16], 9.0f / 20);
  EXPECT_FLOAT_EQ(obs[18], 1.0f);
  EXPECT_FLOAT_EQ(obs[24], 1.0f / 10);  // one active task
  EXPECT_FLOAT_EQ(obs[25], 0.0f);       // none pending
  EXPECT_FLOAT_EQ(obs[26], 1.0f / 200);
  w.step({kNorth});
  const auto next = w.observation(0);
  EXPECT_FLOAT_EQ(next[1], 6.0f / 30);
  EXPECT_FLOAT_EQ(next[15], 4.0f / 30);
  EXPECT_FLOAT_EQ(next[16], 8.0f / 20);
  EXPECT_FLOAT_EQ(next[26], 2.0f / 200);
}

}  // namespace
}  // namespace uavmarl
