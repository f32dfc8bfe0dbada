// core/env/RULES.md section 7: observation size and layout, every field's position and value
// in hand-built states, the ordering of other UAVs and pending tasks, zero-fill.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/env/env.h"
#include "core/env/observation_layout.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kClinic1;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::quiet_config;
using envtest::World;

constexpr float kW = 30.0f;  // grid width = height

TEST(ObservationSize, Is27Plus3TimesOthers) {
  for (int n : {1, 2, 4, 8, 16}) {
    EnvConfig c = quiet_config(n);
    EXPECT_EQ(Env::observation_size(c), 27 + 3 * (n - 1)) << "N = " << n;
    c.obs_pending_tasks = 3;
    EXPECT_EQ(Env::observation_size(c), 27 + 2 * 9 + 3 * (n - 1)) << "N = " << n;
  }
}

TEST(ObservationSize, EnvWritesExactlyThatManyFloats) {
  for (int n : {1, 2, 4, 8, 16}) {
    for (int k : {1, 3}) {
      EnvConfig c;  // Brussels
      c.fleet_size = n;
      c.obs_pending_tasks = k;
      Env env(c, Scenario::load(c));
      env.reset(11);
      const int size = env.observation_size();
      ASSERT_EQ(size, 27 + 9 * (k - 1) + 3 * (n - 1));
      std::vector<int8_t> actions(n, kStay);
      std::vector<float> rewards(n);
      for (int t = 0; t < 30; ++t) env.step(actions, rewards);
      // Sentinels after the block: the writer must stop at fleet x size.
      std::vector<float> out(static_cast<size_t>(n) * size + 8, 12345.0f);
      env.write_observations({out.data(), static_cast<size_t>(n) * size});
      for (size_t j = static_cast<size_t>(n) * size; j < out.size(); ++j) {
        EXPECT_EQ(out[j], 12345.0f);
      }
      for (size_t j = 0; j < static_cast<size_t>(n) * size; ++j) {
        ASSERT_TRUE(std::isfinite(out[j])) << j;
        ASSERT_NE(out[j], 12345.0f) << "unwritten float " << j;
      }
      // write_observations is row-major: row i is write_observation(i).
      std::vector<float> row(size);
      env.write_observation(n - 1, row.data());
      for (int j = 0; j < size; ++j) EXPECT_EQ(row[j], out[(n - 1) * size + j]);
    }
  }
}

// Three UAVs. UAV 0 at (8,6) with payload 3, UAV 1 next to it at (9,6), UAV 2 at (20,20).
// Task 0: urgent for clinic 0 (5,10), source depot 0 (5,5); task 1: standard for clinic 1
// (24,19), source depot 1 (24,24). Both injected at t = 0; one step of staying.
World hand_built() {
  World w(quiet_config(3));
  w.place(0, {8, 6}, 3);
  w.place(1, {9, 6});
  w.place(2, {20, 20});
  w.env.inject_task(0, Urgency::kUrgent);    // deadline 10
  w.env.inject_task(1, Urgency::kStandard);  // deadline 20
  w.step({kStay, kStay, kStay});
  return w;
}

void expect_obs(const std::vector<float>& obs, const std::vector<float>& expected) {
  ASSERT_EQ(obs.size(), expected.size());
  for (size_t j = 0; j < obs.size(); ++j) EXPECT_FLOAT_EQ(obs[j], expected[j]) << "index " << j;
}

TEST(Observation, EveryFieldOfAHandBuiltState) {
  World w = hand_built();
  // clang-format off
  const std::vector<float> expected = {
      // 1. own: x, y, payload / max, holds, battery fraction
      8 / kW, 6 / kW, 3 / 5.0f, 0, 1,
      // 2. others: UAV 1 seen at t = 1 at (9,6): d^2 = 1, age 0;
      1 / kW, 0, 0,
      //    UAV 2 last known at reset on depot 0 (5,5): d^2 = 10, age 1 / 200
      -3 / kW, -1 / kW, 1 / 200.0f,
      // 3. nearest pending: task 0, source (5,5) at 4 cells, target (5,10), urgent,
      //    remaining (10 - 1) / 20
      1, -3 / kW, -1 / kW, -3 / kW, 4 / kW, 0, 1, 0, (10 - 1) / 20.0f,
      // 4. held task: none
      0, 0, 0, 0, 0, 0,
      // 5. nearest depot (5,5); 6. nearest clinic (5,10)
      -3 / kW, -1 / kW, -3 / kW, 4 / kW,
      // 7. global: 2 / 10 active, all pending, t / max_steps
      0.2f, 1.0f, 1 / 200.0f};
  // clang-format on
  expect_obs(w.observation(0), expected);
}

TEST(Observation, SameStateSeenFromAFarUav) {
  World w = hand_built();
  // clang-format off
  const std::vector<float> expected = {
      20 / kW, 20 / kW, 1, 0, 1,
      // UAV 1 known at its home (24,24): d^2 = 32, before UAV 0 known at its home (5,5):
      // d^2 = 450 (distance order, not id order)
      4 / kW, 4 / kW, 1 / 200.0f,
      -15 / kW, -15 / kW, 1 / 200.0f,
      // task 1 from depot 1 at 8 cells (task 0 is 30 away), target (24,19), standard
      1, 4 / kW, 4 / kW, 4 / kW, -1 / kW, 0, 0, 1, (20 - 1) / 20.0f,
      0, 0, 0, 0, 0, 0,
      4 / kW, 4 / kW,   // depot 1
      4 / kW, -1 / kW,  // clinic 1 (24,19)
      0.2f, 1.0f, 1 / 200.0f};
  // clang-format on
  expect_obs(w.observation(2), expected);
}

// obs.offsets = steps: every dx, dy of EveryFieldOfAHandBuiltState in cells, everything
// else (absolute x, y, payload, remaining times, global) unchanged.
TEST(Observation, OffsetsInStepsAreWholeCells) {
  EnvConfig c = quiet_config(3);
  c.obs_offsets = ObsOffsets::kSteps;
  World w(c);
  w.place(0, {8, 6}, 3);
  w.place(1, {9, 6});
  w.place(2, {20, 20});
  w.env.inject_task(0, Urgency::kUrgent);
  w.env.inject_task(1, Urgency::kStandard);
  w.step({kStay, kStay, kStay});
  // clang-format off
  const std::vector<float> expected = {
      8 / kW, 6 / kW, 3 / 5.0f, 0, 1,
      1, 0, 0,
      -3, -1, 1 / 200.0f,
      1, -3, -1, -3, 4, 0, 1, 0, (10 - 1) / 20.0f,
      0, 0, 0, 0, 0, 0,
      -3, -1, -3, 4,
      0.2f, 1.0f, 1 / 200.0f};
  // clang-format on
  expect_obs(w.observation(0), expected);
  // A move west changes the offsets to everything else by exactly one.
  w.step({kWest, kStay, kStay});
  EXPECT_FLOAT_EQ(w.observation(0)[26], -2.0f);  // nearest depot dx
}

// obs.depot_flag: one float after the global block, 1 while a pending task's source is the
// nearest depot; a task once picked up no longer counts.
TEST(Observation, DepotFlagMarksAPendingTaskAtTheNearestDepot) {
  EnvConfig c = quiet_config(2);
  c.obs_depot_flag = true;
  ASSERT_EQ(Env::observation_size(c), 27 + 3 + 1);
  World w(c);
  w.place(0, {6, 5});                        // nearest depot 0 (5,5)
  w.place(1, {20, 20});                      // nearest depot 1 (24,24)
  w.env.inject_task(1, Urgency::kStandard);  // waits at depot 1
  w.step({kStay, kStay});
  EXPECT_FLOAT_EQ(w.observation(0).back(), 0.0f);
  EXPECT_FLOAT_EQ(w.observation(1).back(), 1.0f);
  w.place(1, kDepot1);
  w.step({kStay, kStay});  // UAV 1 on depot 1 picks the task up
  ASSERT_GE(w.env.find_task(0)->holder, 0);
  EXPECT_FLOAT_EQ(w.observation(1).back(), 0.0f);
  w.env.inject_task(0, Urgency::kUrgent);  // now one waits at depot 0
  w.step({kStay, kStay});
  EXPECT_FLOAT_EQ(w.observation(0).back(), 1.0f);
  EXPECT_FLOAT_EQ(w.observation(1).back(), 0.0f);
}

// With both options on, the blocks keep the layout's order: mission progress, then the flag.
TEST(Observation, OptionalBlocksFollowTheLayoutOrder) {
  EnvConfig c = quiet_config(1);
  c.obs_mission_progress = true;
  c.obs_depot_flag = true;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.place(0, {6, 5});
  w.step({kStay});
  const auto obs = w.observation(0);
  ASSERT_EQ(obs.size(), 29u);
  EXPECT_FLOAT_EQ(obs[27], 0.0f);  // nothing delivered or held
  EXPECT_FLOAT_EQ(obs[28], 1.0f);  // the task waits at depot 0
  EXPECT_NE(observation_layout(c).find("mission_progress 27:28"), std::string::npos);
  EXPECT_NE(observation_layout(c).find("depot_flag 28:29"), std::string::npos);
}

TEST(Observation, OthersSortedByDistanceThenId) {
  EnvConfig c = quiet_config(4);
  c.comm_range_m = 40000.0;  // everyone in range: last-known = current
  World w(c);
  w.place(0, {10, 10});
  w.place(1, {13, 10});  // d = 3
  w.place(2, {11, 11});  // d = 1.41 (Manhattan 2): nearest either way
  w.place(3, {10, 7});   // d = 3: ties with UAV 1, lower id first
  w.step_all(kStay);
  const auto obs = w.observation(0);
  const float expected[] = {1 / kW, 1 / kW, 0, 3 / kW, 0, 0, 0, -3 / kW, 0};
  for (int j = 0; j < 9; ++j) EXPECT_FLOAT_EQ(obs[5 + j], expected[j]) << j;
}

TEST(Observation, OthersSortedByLastKnownNotTruePosition) {
  World w(quiet_config(3));
  w.place(0, {12, 12});
  w.place(1, {13, 12});
  w.place(2, {20, 2});
  w.step_all(kStay);  // t = 1: UAV 1 known at (13,12); UAV 2 known at home (5,5)
  w.place(1, {28, 28});
  w.step_all(kStay);  // t = 2: nobody in range of UAV 0
  const auto obs = w.observation(0);
  // UAV 1 (last known d^2 = 1) first, age (2 - 1) / 200; UAV 2 at (5,5), age 2 / 200.
  const float expected[] = {1 / kW, 0, 1 / 200.0f, -7 / kW, -7 / kW, 2 / 200.0f};
  for (int j = 0; j < 6; ++j) EXPECT_FLOAT_EQ(obs[5 + j], expected[j]) << j;
}

TEST(Observation, PendingTasksByDistanceThenUrgencyThenDeadlineZeroFilled) {
  EnvConfig c = quiet_config(1);
  c.obs_pending_tasks = 6;
  World w(c);
  w.place(0, {5, 6});                        // next to depot 0, not on it
  w.env.inject_task(0, Urgency::kStandard);  // a: depot 0, d = 1
  w.env.inject_task(1, Urgency::kCritical);  // b: depot 1, d = 37
  w.env.inject_task(0, Urgency::kCritical);  // c
  w.env.inject_task(0, Urgency::kUrgent);    // d: deadline 10
  w.step({kStay});
  w.env.inject_task(0, Urgency::kUrgent);  // e: deadline 11
  const auto obs = w.observation(0);
  ASSERT_EQ(obs.size(), 5u + 6 * 9 + 13);
  struct Slot {
    Cell source, target;
    int urgency;
    int deadline;
  };
  const Slot order[] = {{kDepot0, kClinic0, 0, 5},   // c: critical
                        {kDepot0, kClinic0, 1, 10},  // d: urgent, earlier deadline
                        {kDepot0, kClinic0, 1, 11},  // e: urgent, later deadline
                        {kDepot0, kClinic0, 2, 20},  // a: standard
                        {kDepot1, kClinic1, 0, 5}};  // b: farthest
  for (int k = 0; k < 5; ++k) {
    const float* s = obs.data() + 5 + 9 * k;
    EXPECT_FLOAT_EQ(s[0], 1.0f) << k;
    EXPECT_FLOAT_EQ(s[1], (order[k].source.x - 5) / kW) << k;
    EXPECT_FLOAT_EQ(s[2], (order[k].source.y - 6) / kW) << k;
    EXPECT_FLOAT_EQ(s[3], (order[k].target.x - 5) / kW) << k;
    EXPECT_FLOAT_EQ(s[4], (order[k].target.y - 6) / kW) << k;
    for (int u = 0; u < 3; ++u) EXPECT_FLOAT_EQ(s[5 + u], u == order[k].urgency ? 1 : 0) << k;
    EXPECT_FLOAT_EQ(s[8], (order[k].deadline - 1) / 20.0f) << k;
  }
  for (int j = 0; j < 9; ++j) EXPECT_EQ(obs[5 + 45 + j], 0.0f);  // sixth slot: zero-filled
  EXPECT_FLOAT_EQ(obs[obs.size() - 2], 1.0f);                    // all 5 active pending
}

TEST(Observation, NearestPendingTaskIsByManhattanDistance) {
  // From (10,10): depot 0 at (14,14) is 8 cells (Euclidean 5.7), depot 1 at (16,10) is 6
  // cells (Euclidean 6). Manhattan picks depot 1's task.
  World w(quiet_config(1), {{14, 14}, {16, 10}}, {{14, 18}, {20, 10}});
  w.place(0, {10, 10});
  w.env.inject_task(0, Urgency::kStandard);  // source depot 0
  w.env.inject_task(1, Urgency::kStandard);  // source depot 1
  ASSERT_EQ(w.env.active_tasks()[1].source_depot, 1);
  w.step({kStay});
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[5], 1.0f);
  EXPECT_FLOAT_EQ(obs[6], 6 / kW);
  EXPECT_FLOAT_EQ(obs[7], 0.0f);
  EXPECT_FLOAT_EQ(obs[8], 10 / kW);
}

TEST(Observation, NoPendingTaskIsAllZeros) {
  EnvConfig c = quiet_config(1);
  c.obs_pending_tasks = 3;
  World w(c);
  w.step({kStay});
  auto obs = w.observation(0);
  for (int j = 5; j < 5 + 27; ++j) EXPECT_EQ(obs[j], 0.0f) << j;
  EXPECT_EQ(obs[obs.size() - 3], 0.0f);  // no active tasks
  EXPECT_EQ(obs[obs.size() - 2], 0.0f);  // pending fraction of nothing: 0
  w.place(0, {12, 12});
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  obs = w.observation(0);
  EXPECT_EQ(obs[5], 1.0f);
  for (int j = 5 + 9; j < 5 + 27; ++j) EXPECT_EQ(obs[j], 0.0f) << j;
}

TEST(Observation, HeldTaskRemainingTimeGoesNegativeWhenLate) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kCritical);  // deadline 5
  w.step({kStay});                           // pickup on depot 0
  for (int t = 2; t <= 8; ++t) w.step({kStay});
  ASSERT_TRUE(w.env.find_task(0)->late);
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[3], 1.0f);
  // held: clinic 0 (5,10) from (5,5), remaining (5 - 8) / 20, critical
  const float held[] = {0, 5 / kW, -3 / 20.0f, 1, 0, 0};
  for (int j = 0; j < 6; ++j) EXPECT_FLOAT_EQ(obs[14 + j], held[j]) << j;
  EXPECT_FLOAT_EQ(obs[24], 0.1f);
  EXPECT_FLOAT_EQ(obs[25], 0.0f);
  EXPECT_FLOAT_EQ(obs[26], 8 / 200.0f);
}

TEST(Observation, PendingFractionCountsHeldTasksAsActive) {
  World w(quiet_config(1));
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(1, Urgency::kStandard);
  w.step({kStay});  // holds the first
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[24], 2 / 10.0f);
  EXPECT_FLOAT_EQ(obs[25], 0.5f);
}

TEST(Observation, NearestDepotAndClinicTiesToLowerIndex) {
  World w(quiet_config(1), {kDepot0, kDepot1}, {{14, 20}, {16, 18}});
  w.place(0, {14, 15});  // depots at 19 and 19; clinics at 5 and 5
  w.step({kStay});
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[20], -9 / kW);
  EXPECT_FLOAT_EQ(obs[21], -10 / kW);
  EXPECT_FLOAT_EQ(obs[22], 0.0f);
  EXPECT_FLOAT_EQ(obs[23], 5 / kW);
}

TEST(Observation, CoordinatesDivideByEachGridDimension) {
  EnvConfig c = quiet_config(1);
  c.grid_width = 20;
  c.grid_height = 40;
  World w(c, {{2, 2}, {18, 38}}, {{2, 30}, {10, 10}});
  w.place(0, {4, 10});
  w.step({kStay});
  const auto obs = w.observation(0);
  EXPECT_FLOAT_EQ(obs[0], 4 / 20.0f);
  EXPECT_FLOAT_EQ(obs[1], 10 / 40.0f);
  EXPECT_FLOAT_EQ(obs[20], -2 / 20.0f);  // depot (2,2)
  EXPECT_FLOAT_EQ(obs[21], -8 / 40.0f);
}

}  // namespace
}  // namespace uavmarl
