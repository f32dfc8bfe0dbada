// core/env/RULES.md section 3 (arrivals) and phase 6: the max_active cap and dropped
// arrivals, t_created, source depots, and the arrival/urgency/clinic distributions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

EnvConfig arriving(double rate, int max_active = 10) {
  EnvConfig c = quiet_config(1);
  c.arrival_rate = rate;
  c.max_active = max_active;
  return c;
}

TEST(Arrivals, MaxActiveCapDropsAndCountsArrivals) {
  World w(arriving(1.0, 3));
  w.place(0, kOpen);  // picks nothing up
  for (int t = 1; t <= 5; ++t) {
    w.step({kStay});
    EXPECT_EQ(w.env.active_tasks().size(), static_cast<size_t>(std::min(t, 3)));
  }
  EXPECT_EQ(w.env.metrics().tasks_created, 3);
  EXPECT_EQ(w.env.metrics().tasks_dropped, 2);
  // Carried tasks count as active too.
  EXPECT_EQ(w.env.inject_task(0, Urgency::kStandard), -1);
}

TEST(Arrivals, HeldTasksCountAgainstMaxActive) {
  World w(arriving(0.0, 1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});  // UAV 0 holds it
  ASSERT_EQ(w.env.uavs()[0].task_id, 0);
  EXPECT_EQ(w.env.inject_task(1, Urgency::kStandard), -1);
}

TEST(Arrivals, NewTaskHasTCreatedEqualToTAndItsClassDeadline) {
  World w(arriving(1.0, 50));
  w.place(0, kOpen);
  for (int t = 1; t <= 30; ++t) {
    w.step({kStay});
    const Task& last = w.env.active_tasks().back();
    EXPECT_EQ(last.created_step, t);
    EXPECT_EQ(last.deadline_step, t + w.config.deadline(last.urgency));
    EXPECT_FALSE(last.restock);
    EXPECT_TRUE(last.patient_alive);
    EXPECT_EQ(last.holder, -1);
    EXPECT_EQ(last.source_depot, w.scenario->source_depot(last.target_clinic));
  }
  EXPECT_EQ(w.env.metrics().tasks_created, 30);
}

TEST(Arrivals, ZeroRateNeverArrives) {
  World w(arriving(0.0));
  for (int t = 0; t < 200 && !w.env.done(); ++t) w.step({kStay});
  EXPECT_EQ(w.env.metrics().tasks_created, 0);
  EXPECT_EQ(w.env.metrics().tasks_dropped, 0);
}

TEST(Arrivals, SourceIsNearestDepotTiesToLowerIndex) {
  // Depot 0 (5,5), depot 1 (24,24).
  const std::vector<Cell> clinics = {{14, 15},   // 19 vs 19: tie -> 0
                                     {15, 14},   // 19 vs 19: tie -> 0
                                     {15, 15},   // 20 vs 18 -> 1
                                     {5, 10},    // 5 vs 33 -> 0
                                     {20, 24}};  // 34 vs 4 -> 1
  World w(arriving(0.0), {kDepot0, kDepot1}, clinics);
  const int expected[] = {0, 0, 1, 0, 1};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(w.scenario->source_depot(c), expected[c]) << "clinic " << c;
    const int id = w.env.inject_task(c, Urgency::kStandard);
    EXPECT_EQ(w.task(id)->source_depot, expected[c]) << "clinic " << c;
  }
  // Same geometry, depots listed the other way round: the tie goes to the new index 0.
  World swapped(arriving(0.0), {kDepot1, kDepot0}, clinics);
  const int expected_swapped[] = {0, 0, 0, 1, 0};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(swapped.scenario->source_depot(c), expected_swapped[c]) << "clinic " << c;
  }
}

struct Tally {
  int steps = 0;
  int arrivals = 0;
  int dropped = 0;
  std::array<int, 3> by_urgency{};
  std::array<int, 6> by_clinic{};
};

Tally run_arrivals(const EnvConfig& config, int seeds) {
  const auto scenario = Scenario::load(config);
  Env env(config, scenario);
  env.set_record_tasks(true);
  Tally tally;
  std::vector<int8_t> actions(config.fleet_size, kStay);
  std::vector<float> rewards(config.fleet_size);
  for (int seed = 0; seed < seeds; ++seed) {
    env.reset(1000 + seed);
    while (!env.done()) {
      env.step(actions, rewards);
      ++tally.steps;
    }
    const EpisodeMetrics& m = env.metrics();
    tally.arrivals += m.tasks_created + m.tasks_dropped;
    tally.dropped += m.tasks_dropped;
    for (const TaskRecord& r : env.task_log()) {
      ++tally.by_urgency[static_cast<int>(r.urgency)];
      ++tally.by_clinic[r.target_clinic];
    }
  }
  return tally;
}

TEST(Arrivals, DefaultRateUrgencyAndClinicDistributions) {
  EnvConfig c;  // Brussels, 6 clinics, lambda 0.2, p = 0.15 / 0.35 / 0.50
  c.fleet_size = 1;
  c.consumption = 0.0;
  c.max_active = 200;  // never full: every arrival is created
  const Tally t = run_arrivals(c, 300);
  ASSERT_EQ(t.steps, 300 * 200);
  EXPECT_EQ(t.dropped, 0);
  const double n = t.arrivals;
  // 60000 Bernoulli(0.2) trials: sd of the rate 0.0016.
  EXPECT_NEAR(n / t.steps, 0.2, 0.01);
  // ~12000 tasks: sd of each fraction <= 0.0046.
  EXPECT_NEAR(t.by_urgency[0] / n, 0.15, 0.02);
  EXPECT_NEAR(t.by_urgency[1] / n, 0.35, 0.02);
  EXPECT_NEAR(t.by_urgency[2] / n, 0.50, 0.02);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(t.by_clinic[k] / n, 1.0 / 6.0, 0.02) << "clinic " << k;
}

TEST(Arrivals, ConfiguredRateAndProbabilitiesAreUsed) {
  EnvConfig c;
  c.fleet_size = 1;
  c.consumption = 0.0;
  c.max_active = 200;
  c.arrival_rate = 0.45;
  c.urgency_probability = {0.6, 0.1, 0.3};
  c.clinics = 4;
  const Tally t = run_arrivals(c, 150);
  const double n = t.arrivals;
  EXPECT_NEAR(n / t.steps, 0.45, 0.015);
  EXPECT_NEAR(t.by_urgency[0] / n, 0.6, 0.02);
  EXPECT_NEAR(t.by_urgency[1] / n, 0.1, 0.02);
  EXPECT_NEAR(t.by_urgency[2] / n, 0.3, 0.02);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(t.by_clinic[k] / n, 0.25, 0.02) << "clinic " << k;
  EXPECT_EQ(t.by_clinic[4] + t.by_clinic[5], 0);
}

}  // namespace
}  // namespace uavmarl
