// The wind-down of core/env/RULES.md section 6: once mission.tasks_to_complete deliveries
// are done no new task is taken, and the mission succeeds when the held ones land.
#include <gtest/gtest.h>

#include <vector>

#include "tests/core/env/env_test_helpers.h"

namespace uavmarl::envtest {
namespace {

// Quota 1; UAVs 0 and 1 take tasks A and B at depot 0, UAV 2 waits there with no task.
// UAV 0 delivers A at t = 6 (the quota), then task C arrives at depot 0.
World quota_reached(bool wind_down) {
  EnvConfig c = quiet_config(3);
  c.tasks_to_complete = 1;
  c.wind_down = wind_down;
  World w(c);
  w.place(1, kDepot0);
  w.place(2, kOpen);
  w.env.inject_task(0, Urgency::kStandard);  // A
  w.env.inject_task(0, Urgency::kStandard);  // B
  w.step({kStay, kStay, kStay});             // both picked up
  w.place(2, kDepot0);
  for (int k = 0; k < 5; ++k) w.step({kNorth, kStay, kStay});  // A delivered at t = 6
  EXPECT_EQ(w.env.metrics().delivered, 1);
  w.env.inject_task(0, Urgency::kStandard);  // C
  return w;
}

TEST(WindDown, NoPickupOnceTheQuotaIsDelivered) {
  World w = quota_reached(true);
  const StepResult r = w.step({kStay, kStay, kStay});  // UAV 2 stays on depot 0
  EXPECT_FALSE(r.done());
  EXPECT_EQ(w.env.uavs()[2].task_id, -1);
  EXPECT_EQ(w.env.metrics().pickups, 2);
  EXPECT_EQ(w.task(2)->holder, -1);  // C stays pending, with its deadline
}

TEST(WindDown, SucceedsOnceTheHeldTasksAreDelivered) {
  World w = quota_reached(true);
  StepResult r;
  for (int k = 0; k < 5; ++k) r = w.step({kStay, kNorth, kStay});  // B lands at t = 11
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(w.env.metrics().delivered, 2);
  EXPECT_EQ(w.env.metrics().active_at_end, 1);  // C, pending
}

TEST(WindDown, OffPickupsGoOnAndTheMissionWaitsForEveryHeldTask) {
  World w = quota_reached(false);
  w.step({kStay, kStay, kStay});
  EXPECT_EQ(w.env.uavs()[2].task_id, 2);  // UAV 2 took C
  StepResult r;
  for (int k = 0; k < 5; ++k) r = w.step({kStay, kNorth, kStay});
  EXPECT_EQ(w.env.metrics().delivered, 2);  // B landed
  EXPECT_FALSE(r.done());                   // but UAV 2 holds C
}

TEST(WindDown, EpisodesAgreeBitForBitUntilTheQuotaIsReached) {
  // The only difference between the readings is the pickup refused after the quota.
  EnvConfig on = quiet_config(6);
  on.arrival_rate = 0.3;
  on.consumption = 0.1;
  on.tasks_to_complete = 5;
  EnvConfig off = on;
  off.wind_down = false;
  World a(on), b(off);
  std::vector<int8_t> actions(6);
  int steps = 0;
  while (a.env.metrics().delivered < on.tasks_to_complete && !a.env.done()) {
    seek_policy(a.env, actions);
    a.step(actions);
    b.step(actions);
    ++steps;
    ASSERT_EQ(a.rewards, b.rewards) << "t = " << steps;
    ASSERT_EQ(a.observation(0), b.observation(0)) << "t = " << steps;
  }
  EXPECT_EQ(b.env.metrics().delivered, on.tasks_to_complete);
  EXPECT_GT(steps, 10);
}

}  // namespace
}  // namespace uavmarl::envtest
