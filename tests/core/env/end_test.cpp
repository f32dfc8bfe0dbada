// core/env/RULES.md section 6: mission success, failure when every UAV is grounded, and
// truncation at max_steps, reported apart.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic1;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

constexpr Cell kNearClinic{5, 7};  // 2 cells north of depot 0

World near_world(EnvConfig c) { return World(c, {kDepot0, kDepot1}, {kNearClinic, kClinic1}); }

TEST(End, SuccessNeedsTasksToCompleteDelivered) {
  EnvConfig c = quiet_config(1);
  c.tasks_to_complete = 2;
  World w = near_world(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kNorth});
  StepResult r = w.step({kNorth});  // first delivery, t = 3
  ASSERT_EQ(w.env.metrics().delivered, 1);
  EXPECT_FALSE(r.done());
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kSouth});
  w.step({kSouth});
  w.step({kStay});  // pickup
  w.step({kNorth});
  r = w.step({kNorth});
  ASSERT_EQ(w.env.metrics().delivered, 2);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(w.env.done());
  EXPECT_TRUE(w.env.metrics().success);
  EXPECT_TRUE(w.env.metrics().terminated);
  EXPECT_FALSE(w.env.metrics().truncated);
  EXPECT_EQ(w.env.metrics().steps, 8);
}

TEST(End, SuccessNeedsNobodyHoldingATask) {
  EnvConfig c = quiet_config(2);
  c.tasks_to_complete = 1;
  World w = near_world(c);
  w.place(1, kDepot0);
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});  // both pick up
  ASSERT_GE(w.env.uavs()[0].task_id, 0);
  ASSERT_GE(w.env.uavs()[1].task_id, 0);
  w.step({kNorth, kStay});
  StepResult r = w.step({kNorth, kStay});
  ASSERT_EQ(w.env.metrics().delivered, 1);
  EXPECT_FALSE(r.done());  // UAV 1 still holds a task
  w.step({kStay, kNorth});
  r = w.step({kStay, kNorth});
  ASSERT_EQ(w.env.metrics().delivered, 2);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
}

TEST(End, AllGroundedIsATerminatedFailure) {
  World w(quiet_config(2));
  w.place(0, kOpen);
  w.place(1, {20, 12});
  w.uav(0).battery_wh = 0.8;
  w.uav(1).battery_wh = 1.6;
  StepResult r = w.step({kEast, kEast});
  EXPECT_FALSE(r.done());  // only UAV 0 is grounded
  r = w.step({kEast, kEast});
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(w.env.metrics().terminated);
  EXPECT_FALSE(w.env.metrics().success);
  EXPECT_EQ(w.env.metrics().steps, 2);
}

TEST(End, TimeOutAtMaxStepsIsTruncatedNotTerminated) {
  EnvConfig c = quiet_config(1);
  c.max_steps = 5;
  World w(c);
  for (int t = 1; t <= 4; ++t) {
    const StepResult r = w.step({kStay});
    EXPECT_FALSE(r.done()) << "t = " << t;
  }
  const StepResult r = w.step({kStay});
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(w.env.metrics().truncated);
  EXPECT_FALSE(w.env.metrics().terminated);
  EXPECT_EQ(w.env.metrics().steps, 5);
  EXPECT_THROW(w.step({kStay}), std::logic_error);
}

TEST(End, DefaultEpisodeTruncatesAtStep200) {
  World w(quiet_config(1));
  int steps = 0;
  StepResult r;
  while (!r.done()) {
    r = w.step({kStay});
    ++steps;
  }
  EXPECT_EQ(steps, 200);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

TEST(End, SuccessOnTheLastStepIsTerminatedNotTruncated) {
  EnvConfig c = quiet_config(1);
  c.tasks_to_complete = 1;
  c.max_steps = 3;
  World w = near_world(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kNorth});
  const StepResult r = w.step({kNorth});
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.truncated);
}

TEST(End, ActiveTasksAtEndAreRecordedAndResetStartsAfresh) {
  EnvConfig c = quiet_config(1);
  c.max_steps = 3;
  World w(c);
  w.place(0, kDepot1);
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kUrgent);
  for (int t = 0; t < 3; ++t) w.step({kStay});
  EXPECT_EQ(w.env.metrics().active_at_end, 2);
  w.env.reset(9);
  EXPECT_FALSE(w.env.done());
  EXPECT_EQ(w.env.step_count(), 0);
  EXPECT_TRUE(w.env.active_tasks().empty());
  EXPECT_EQ(w.env.metrics().tasks_created, 0);
  EXPECT_EQ(w.env.metrics().seed, 9u);
  EXPECT_NO_THROW(w.step({kStay}));
}

}  // namespace
}  // namespace uavmarl
