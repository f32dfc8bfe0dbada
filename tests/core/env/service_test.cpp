// core/env/RULES.md section 4, phase 3 (service): refill, pickup priority, delivery on time,
// service energy and time, one task per UAV, the random service order.
#include <gtest/gtest.h>

#include <set>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kClinic1;
using envtest::kDepot0;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

TEST(Refill, StayOnADepotWithPayloadBelowMaxRefillsToMax) {
  World w(quiet_config(1));
  w.place(0, kDepot0, 2);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].payload, 5);
  EXPECT_FLOAT_EQ(w.rewards[0], 1.0f);  // refill; no idle penalty on a depot
}

TEST(Refill, MovingOntoADepotDoesNotRefill) {
  World w(quiet_config(1));
  w.place(0, {5, 4}, 2);
  w.step({kNorth});
  ASSERT_EQ(w.env.uavs()[0].cell, kDepot0);
  EXPECT_EQ(w.env.uavs()[0].payload, 2);
  EXPECT_FLOAT_EQ(w.rewards[0], -0.001f + 2.0f);  // move cost + depot visit (2 <= 5/2)
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].payload, 5);
}

TEST(Refill, StayOffADepotDoesNotRefill) {
  World w(quiet_config(1));
  w.place(0, kOpen, 2);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].payload, 2);
  w.place(0, kClinic0, 2);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].payload, 2);
}

TEST(Refill, FullPayloadGetsNoRefillReward) {
  World w(quiet_config(1));
  w.step({kStay});  // at home, depot 0, payload 5
  EXPECT_EQ(w.env.uavs()[0].payload, 5);
  EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
}

TEST(Pickup, HighestUrgencyThenEarliestDeadlineThenLowestId) {
  World w(quiet_config(1));
  const int standard = w.env.inject_task(0, Urgency::kStandard);
  const int urgent = w.env.inject_task(0, Urgency::kUrgent);
  const int critical_a = w.env.inject_task(0, Urgency::kCritical);
  const int critical_b = w.env.inject_task(0, Urgency::kCritical);  // same deadline, higher id
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].task_id, critical_a);
  EXPECT_EQ(w.task(critical_a)->holder, 0);
  EXPECT_EQ(w.task(critical_b)->holder, -1);
  EXPECT_EQ(w.task(urgent)->holder, -1);
  EXPECT_EQ(w.task(standard)->holder, -1);
  EXPECT_EQ(w.env.uavs()[0].payload, 4);
}

TEST(Pickup, EarlierDeadlineFirstWithinAClass) {
  // Within one class a task created earlier has the earlier deadline (and the lower id).
  World w(quiet_config(2));
  w.place(0, kOpen);  // away from depot 0 while the tasks appear
  w.place(1, kOpen);
  const int early = w.env.inject_task(0, Urgency::kUrgent);  // t = 0, deadline 10
  w.step({kStay, kStay});
  const int late = w.env.inject_task(0, Urgency::kUrgent);        // t = 1, deadline 11
  const int critical = w.env.inject_task(0, Urgency::kCritical);  // t = 1, deadline 6
  ASSERT_EQ(w.task(early)->deadline_step, 10);
  ASSERT_EQ(w.task(late)->deadline_step, 11);
  w.place(0, kDepot0);
  w.place(1, kDepot0);
  w.step({kStay, kStay});  // whatever the service order: the critical, then the early urgent
  std::set<int> held{w.env.uavs()[0].task_id, w.env.uavs()[1].task_id};
  EXPECT_EQ(held, (std::set<int>{critical, early}));
  EXPECT_EQ(w.task(late)->holder, -1);
}

TEST(Pickup, AllCompetitorsGetTasksInPriorityOrder) {
  World w(quiet_config(4));
  for (int i = 0; i < 4; ++i) w.place(i, kDepot0);
  const int s = w.env.inject_task(0, Urgency::kStandard);
  const int u = w.env.inject_task(0, Urgency::kUrgent);
  const int c = w.env.inject_task(0, Urgency::kCritical);
  w.env.inject_task(0, Urgency::kStandard);  // the fifth task stays pending
  w.env.inject_task(0, Urgency::kStandard);
  const int c2 = w.env.inject_task(0, Urgency::kCritical);
  w.step_all(kStay);
  std::set<int> held;
  for (const Uav& uav : w.env.uavs()) held.insert(uav.task_id);
  EXPECT_EQ(held, (std::set<int>{c, c2, u, s}));
}

TEST(Pickup, OnlyTasksSourcedAtThatDepot) {
  World w(quiet_config(1));
  w.env.inject_task(1, Urgency::kCritical);  // clinic 1 is supplied by depot 1
  w.step({kStay});                           // UAV 0 on depot 0
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  EXPECT_EQ(w.env.uavs()[0].payload, 5);
}

TEST(Pickup, NeedsPayloadAtLeastOne) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.place(0, {5, 4}, 0);
  w.step({kNorth});  // onto depot 0 with an empty payload: no refill (moved), no pickup
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  EXPECT_EQ(w.env.uavs()[0].payload, 0);
  w.step({kStay});  // refill, then pickup
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
  EXPECT_EQ(w.env.uavs()[0].payload, 4);
}

TEST(Pickup, PickupOnArrivalAtTheDepotDecrementsPayload) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.place(0, {5, 4}, 3);
  w.step({kNorth});
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
  EXPECT_EQ(w.env.uavs()[0].payload, 2);
}

TEST(Pickup, OneTaskPerUav) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kCritical);
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].task_id, 1);
  w.step({kStay});
  w.step({kStay});
  EXPECT_EQ(w.env.uavs()[0].task_id, 1);
  EXPECT_EQ(w.task(0)->holder, -1);
  EXPECT_EQ(w.env.uavs()[0].payload, 5);  // refilled after the pickup, one unit used once
}

TEST(Pickup, CostsServiceEnergy) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 500.0 - 0.8);
  EXPECT_DOUBLE_EQ(w.env.metrics().energy_wh, 0.8);
}

// Urgent task injected at t = 0 (deadline 10), picked up at t = 1, carried to (5,9) by
// t = 5, and then held until the step that lands on clinic 0.
World carry_and_deliver_at(int delivery_step) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kUrgent);
  w.step({kStay});
  for (int k = 0; k < 4; ++k) w.step({kNorth});
  while (w.env.step_count() < delivery_step - 1) w.step({kStay});
  w.step({kNorth});
  return w;
}

TEST(Delivery, AtTheDeadlineIsOnTime) {
  World w = carry_and_deliver_at(10);
  ASSERT_EQ(w.env.step_count(), 10);
  EXPECT_EQ(w.env.uavs()[0].cell, kClinic0);
  EXPECT_EQ(w.env.metrics().delivered, 1);
  EXPECT_EQ(w.env.metrics().delivered_on_time, 1);
  EXPECT_EQ(w.env.metrics().delivered_late, 0);
  EXPECT_EQ(w.env.metrics().on_time_by_urgency[1], 1);
  // move -0.001, distance reduction 0.3, progress 0.5, delivery 50, urgent bonus 10,
  // early 5 * (10 - 10) / 10 = 0.
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5 + 50.0 + 10.0));
  EXPECT_EQ(w.env.uavs()[0].task_id, -1);
  EXPECT_TRUE(w.env.active_tasks().empty());
}

TEST(Delivery, OneStepAfterTheDeadlineIsLate) {
  World w = carry_and_deliver_at(11);
  ASSERT_EQ(w.env.step_count(), 11);
  EXPECT_EQ(w.env.metrics().delivered, 1);
  EXPECT_EQ(w.env.metrics().delivered_on_time, 0);
  EXPECT_EQ(w.env.metrics().delivered_late, 1);
  // The deadline check runs before service: the task goes late (violation, to the
  // holder) and is then delivered late (no bonus, no early term).
  EXPECT_FLOAT_EQ(w.rewards[0], static_cast<float>(-0.001 + 0.3 + 0.5 - 15.0 + 50.0));
  EXPECT_EQ(w.env.metrics().latency_steps_sum, 11);
}

TEST(Delivery, OnlyOnTheHeldTasksTargetClinic) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.place(0, kClinic1);
  w.step({kStay});
  EXPECT_EQ(w.env.metrics().delivered, 0);
  EXPECT_EQ(w.env.uavs()[0].task_id, 0);
  w.place(0, kClinic0);
  w.step({kStay});  // staying on the target delivers too
  EXPECT_EQ(w.env.metrics().delivered, 1);
}

TEST(Delivery, CostsServiceEnergy) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.place(0, kClinic0);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.uavs()[0].battery_wh, 500.0 - 0.8 - 0.8);
  EXPECT_DOUBLE_EQ(w.env.metrics().energy_wh, 1.6);
}

TEST(MissionTime, ServiceSecondsAddedToStepsWithPickupOrDelivery) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});  // pickup: 8 + 5
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 13.0);
  for (int k = 0; k < 4; ++k) w.step({kNorth});  // 4 x 8
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 45.0);
  w.step({kNorth});  // delivery: 8 + 5
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 58.0);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 66.0);
}

TEST(MissionTime, StepLastsCellOverSpeed) {
  EnvConfig c = quiet_config(1);
  c.speed_mps = 40.0;  // dt = 400 / 40 = 10 s
  c.service_s = 3.0;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 13.0);
  w.step({kNorth});
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 23.0);
}

TEST(MissionTime, SeveralServicesInOneStepAddServiceSecondsOnce) {
  World w(quiet_config(2));
  w.place(1, kDepot0);
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});
  ASSERT_GE(w.env.uavs()[0].task_id, 0);
  ASSERT_GE(w.env.uavs()[1].task_id, 0);
  EXPECT_DOUBLE_EQ(w.env.metrics().mission_time_s, 13.0);
}

TEST(ServiceOrder, FreshRandomPermutationEachStep) {
  // Two UAVs on depot 0 compete for one task: over many seeds both must win sometimes
  // (a fixed index order would always hand it to UAV 0).
  int wins[2] = {0, 0};
  for (uint64_t seed = 0; seed < 64; ++seed) {
    World w(quiet_config(2), {kDepot0, envtest::kDepot1}, {kClinic0, kClinic1}, seed);
    w.place(1, kDepot0);
    w.env.inject_task(0, Urgency::kStandard);
    w.step({kStay, kStay});
    for (int i = 0; i < 2; ++i) wins[i] += w.env.uavs()[i].task_id == 0;
  }
  EXPECT_EQ(wins[0] + wins[1], 64);
  EXPECT_GT(wins[0], 10);
  EXPECT_GT(wins[1], 10);
}

}  // namespace
}  // namespace uavmarl
