// core/env/RULES.md section 8 (metrics) and the conflicts metric of section 2: counters that
// balance over random play, on_time_feasible, conflicts, distance and energy, rates.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

void expect_balanced(const EpisodeMetrics& m, const std::string& where) {
  EXPECT_EQ(m.tasks_created, m.delivered + m.expired + m.active_at_end) << where;
  EXPECT_EQ(m.delivered, m.delivered_on_time + m.delivered_late) << where;
  EXPECT_EQ(std::accumulate(m.created_by_urgency.begin(), m.created_by_urgency.end(), 0),
            m.tasks_created)
      << where;
  EXPECT_EQ(std::accumulate(m.on_time_by_urgency.begin(), m.on_time_by_urgency.end(), 0),
            m.delivered_on_time)
      << where;
  for (int k = 0; k < kUrgencyCount; ++k) {
    EXPECT_LE(m.on_time_by_urgency[k], m.created_by_urgency[k]) << where;
  }
  EXPECT_LE(m.on_time_feasible, m.tasks_created) << where;
  EXPECT_GE(m.on_time_feasible, 0) << where;
  EXPECT_LE(m.deaths, m.created_by_urgency[0]) << where;
  EXPECT_LE(m.restocks_created, m.tasks_created) << where;
  EXPECT_GE(m.tasks_dropped, 0) << where;
  EXPECT_TRUE(m.terminated || m.truncated) << where;
  EXPECT_FALSE(m.terminated && m.truncated) << where;
  EXPECT_TRUE(!m.success || m.terminated) << where;
}

TEST(Metrics, CountersBalanceOverRandomAndHeuristicPlay) {
  int delivered = 0, expired = 0, dropped = 0, successes = 0, restocks = 0, deaths = 0;
  for (int fleet : {2, 8}) {
    EnvConfig c;  // Brussels defaults
    c.fleet_size = fleet;
    c.arrival_rate = 0.3;
    c.consumption = 0.2;  // restocks too
    Env env(c, Scenario::load(c));
    std::vector<int8_t> actions(fleet);
    std::vector<float> rewards(fleet);
    Rng policy_rng(77);
    for (uint64_t seed = 0; seed < 60; ++seed) {
      env.reset(seed);
      const bool random = seed % 2 == 0;
      while (!env.done()) {
        if (random) {
          envtest::random_policy(policy_rng, actions);
        } else {
          envtest::seek_policy(env, actions);
        }
        env.step(actions, rewards);
      }
      const EpisodeMetrics& m = env.metrics();
      expect_balanced(m, "N = " + std::to_string(fleet) + " seed " + std::to_string(seed));
      EXPECT_EQ(m.active_at_end, static_cast<int>(env.active_tasks().size()));
      EXPECT_EQ(m.steps, env.step_count());
      EXPECT_EQ(m.seed, seed);
      delivered += m.delivered;
      expired += m.expired;
      dropped += m.tasks_dropped;
      successes += m.success;
      restocks += m.restocks_created;
      deaths += m.deaths;
    }
  }
  // The play must exercise every counter for the balance to mean something.
  EXPECT_GT(delivered, 0);
  EXPECT_GT(expired, 0);
  EXPECT_GT(dropped, 0);
  EXPECT_GT(successes, 0);
  EXPECT_GT(restocks, 0);
  EXPECT_GT(deaths, 0);
}

TEST(Metrics, ConflictsCountCellsWithTwoOrMoreUavsEveryStep) {
  World w(quiet_config(5));
  for (int i = 0; i < 3; ++i) w.place(i, kOpen);  // three in one cell: one conflict
  w.place(3, {20, 12});
  w.place(4, {21, 12});
  w.step_all(kStay);
  EXPECT_EQ(w.env.metrics().conflicts, 1);
  w.step({kStay, kStay, kStay, kEast, kWest});  // UAVs 3 and 4 swap cells: still apart
  EXPECT_EQ(w.env.metrics().conflicts, 2);
  w.step({kStay, kStay, kStay, kWest, kStay});  // now 3 joins 4 at (20,12)
  EXPECT_EQ(w.env.metrics().conflicts, 4);
  w.step({kNorth, kSouth, kEast, kNorth, kSouth});  // everyone apart
  EXPECT_EQ(w.env.metrics().conflicts, 4);
}

TEST(Metrics, DefaultFleetAtHomeHasTwoConflictsPerStep) {
  World w(quiet_config(8));  // 4 UAVs on each depot
  w.step_all(kStay);
  w.step_all(kStay);
  EXPECT_EQ(w.env.metrics().conflicts, 4);
}

TEST(Metrics, OnTimeFeasibleAtCreation) {
  // Critical task for clinic 0: source depot 0 -> clinic 0 is 5 cells, deadline 5.
  {
    World w(quiet_config(1));  // on depot 0: 0 + 5 <= 5
    w.env.inject_task(0, Urgency::kCritical);
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
  }
  {
    World w(quiet_config(1));
    w.place(0, {5, 4});  // 1 + 5 > 5
    w.env.inject_task(0, Urgency::kCritical);
    EXPECT_EQ(w.env.metrics().on_time_feasible, 0);
    w.env.inject_task(0, Urgency::kUrgent);  // 1 + 5 <= 10
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
  }
  {
    World w(quiet_config(1));
    w.place(0, kOpen);  // (12,12): 7 + 7 + 5 = 19 <= 20
    w.env.inject_task(0, Urgency::kStandard);
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
    w.place(0, {14, 12});  // 9 + 7 + 5 > 20
    w.env.inject_task(0, Urgency::kStandard);
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
  }
  {
    // A UAV holding a task does not count.
    World w(quiet_config(2));
    w.place(1, kDepot1);
    w.env.inject_task(0, Urgency::kStandard);
    w.step({kStay, kStay});
    ASSERT_EQ(w.env.uavs()[0].task_id, 0);
    w.env.inject_task(0, Urgency::kCritical);  // UAV 0 is on depot 0 but busy; UAV 1 far
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
  }
  {
    // Arrivals are judged when created, against the UAVs' positions then.
    EnvConfig c = quiet_config(1);
    c.arrival_rate = 1.0;
    c.urgency_probability = {1.0, 0.0, 0.0};
    World w(c, {kDepot0}, {envtest::kClinic0});
    w.step({kStay});  // on depot 0
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
    ASSERT_EQ(w.env.uavs()[0].task_id, -1);  // the arrival came after service
    w.step({kSouth});                        // (5,4) when task 1 arrives: 1 + 5 > 5
    ASSERT_EQ(w.env.uavs()[0].task_id, -1);
    EXPECT_EQ(w.env.metrics().tasks_created, 2);
    EXPECT_EQ(w.env.metrics().on_time_feasible, 1);
  }
}

TEST(Metrics, DistanceAndEnergyFollowMovesAndServices) {
  EnvConfig c;
  c.fleet_size = 4;
  c.arrival_rate = 0.3;
  Env env(c, Scenario::load(c));
  env.reset(5);
  std::vector<int8_t> actions(4);
  std::vector<float> rewards(4);
  int moves = 0, pickups = 0;
  while (!env.done()) {
    envtest::seek_policy(env, actions);
    const auto before = env.uavs();
    env.step(actions, rewards);
    for (int i = 0; i < 4; ++i) {
      moves += !(before[i].cell == env.uavs()[i].cell);
      pickups += before[i].task_id < 0 && env.uavs()[i].task_id >= 0;
      // a UAV that delivers and picks up in one step is impossible (depot != clinic)
    }
  }
  const EpisodeMetrics& m = env.metrics();
  ASSERT_GT(m.delivered, 0);
  EXPECT_NEAR(m.distance_km, 0.4 * moves, 1e-9);
  EXPECT_NEAR(m.energy_wh, 0.8 * (moves + pickups + m.delivered), 1e-9);
  double drained = 0.0;
  for (const Uav& u : env.uavs()) drained += 500.0 - u.battery_wh;
  EXPECT_NEAR(m.energy_wh, drained, 1e-9);
}

TEST(Metrics, OnTimeRates) {
  EpisodeMetrics m;
  EXPECT_TRUE(std::isnan(m.on_time_rate()));
  EXPECT_TRUE(std::isnan(m.mean_latency_steps()));
  m.tasks_created = 8;
  m.delivered_on_time = 2;
  m.created_by_urgency = {4, 0, 4};
  m.on_time_by_urgency = {1, 0, 1};
  m.delivered = 4;
  m.latency_steps_sum = 10;
  m.episode_return = 12.0;
  EXPECT_DOUBLE_EQ(m.on_time_rate(), 0.25);
  EXPECT_DOUBLE_EQ(m.on_time_rate(Urgency::kCritical), 0.25);
  EXPECT_TRUE(std::isnan(m.on_time_rate(Urgency::kUrgent)));
  EXPECT_DOUBLE_EQ(m.mean_latency_steps(), 2.5);
  EXPECT_DOUBLE_EQ(m.return_per_uav(4), 3.0);
}

TEST(Metrics, TaskLogRecordsPickupAndDelivery) {
  World w(quiet_config(1));
  w.env.set_record_tasks(true);
  w.env.inject_task(0, Urgency::kUrgent);
  w.step({kStay});
  for (int k = 0; k < 5; ++k) w.step({kNorth});
  ASSERT_EQ(w.env.task_log().size(), 1u);
  const TaskRecord& r = w.env.task_log()[0];
  EXPECT_EQ(r.picked_up_step, 1);
  EXPECT_EQ(r.delivered_step, 6);
  EXPECT_EQ(r.holder, 0);
  EXPECT_EQ(r.deadline_step, 10);
}

}  // namespace
}  // namespace uavmarl
