// core/env/RULES.md section 7, against a plain reference: the observation writer takes
// shortcuts for speed (the others ranked by counting with the UAV itself ranked last, the
// nearest pending task from the depots' best tasks, held tasks found once per call). This
// test writes every observation again the straightforward way (sorts, linear searches,
// nearest facilities by direct search) and requires the same bits, on random and
// seeking play over fleets, observation options and scenarios with ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <tuple>
#include <vector>

#include "core/env/env.h"
#include "core/random/rng.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

// Nearest by Manhattan distance, ties to the lower index, by a search over every facility.
int nearest_by_search(Cell at, const std::vector<Facility>& facilities) {
  int best = 0;
  for (int k = 1; k < static_cast<int>(facilities.size()); ++k) {
    if (manhattan(at, facilities[k].cell) < manhattan(at, facilities[best].cell)) best = k;
  }
  return best;
}

void write_urgency(Urgency u, float* out) {
  out[0] = u == Urgency::kCritical ? 1.0f : 0.0f;
  out[1] = u == Urgency::kUrgent ? 1.0f : 0.0f;
  out[2] = u == Urgency::kStandard ? 1.0f : 0.0f;
}

// The observation of UAV i, written from the rules with no shortcut.
std::vector<float> reference_observation(const Env& env, int i) {
  const EnvConfig& config = env.config();
  const Scenario& s = env.scenario();
  const int n = env.fleet_size();
  const int t = env.step_count();
  const float inv_w = 1.0f / static_cast<float>(s.width());
  const float inv_h = 1.0f / static_cast<float>(s.height());
  const float inv_max_steps = 1.0f / static_cast<float>(config.max_steps);
  const float inv_standard = 1.0f / static_cast<float>(config.deadline(Urgency::kStandard));
  const bool in_steps = config.obs_offsets == ObsOffsets::kSteps;
  const float ox = in_steps ? 1.0f : inv_w;
  const float oy = in_steps ? 1.0f : inv_h;
  const Uav& self = env.uavs()[i];
  const Cell at = self.cell;
  std::vector<float> out;
  auto offset = [&](Cell to) {
    out.push_back(static_cast<float>(to.x - at.x) * ox);
    out.push_back(static_cast<float>(to.y - at.y) * oy);
  };
  auto urgency = [&](Urgency u) {
    float one_hot[3];
    write_urgency(u, one_hot);
    out.insert(out.end(), one_hot, one_hot + 3);
  };
  out.push_back(static_cast<float>(at.x) * inv_w);
  out.push_back(static_cast<float>(at.y) * inv_h);
  out.push_back(static_cast<float>(self.payload) / static_cast<float>(config.payload_max));
  out.push_back(self.task_id >= 0 ? 1.0f : 0.0f);
  out.push_back(static_cast<float>(self.battery_wh / config.battery_wh));

  std::vector<std::tuple<int64_t, int>> others;
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    const Cell c = env.sighting(i, j).cell;
    const int64_t dx = c.x - at.x, dy = c.y - at.y;
    others.emplace_back(dx * dx + dy * dy, j);
  }
  std::sort(others.begin(), others.end());
  for (const auto& [d2, j] : others) {
    offset(env.sighting(i, j).cell);
    out.push_back(static_cast<float>(t - env.sighting(i, j).step) * inv_max_steps);
  }

  std::vector<std::tuple<int, int, int, int>> pending;  // distance, urgency, deadline, index
  std::vector<const Task*> pending_tasks;
  for (const Task& task : env.active_tasks()) {
    if (task.holder >= 0) continue;
    pending.emplace_back(manhattan(at, s.depot_cell(task.source_depot)),
                         static_cast<int>(task.urgency), task.deadline_step,
                         static_cast<int>(pending_tasks.size()));
    pending_tasks.push_back(&task);
  }
  std::sort(pending.begin(), pending.end());
  for (int k = 0; k < config.obs_pending_tasks; ++k) {
    if (k >= static_cast<int>(pending.size())) {
      out.insert(out.end(), 9, 0.0f);
      continue;
    }
    const Task& task = *pending_tasks[std::get<3>(pending[k])];
    out.push_back(1.0f);
    offset(s.depot_cell(task.source_depot));
    offset(s.clinic_cell(task.target_clinic));
    urgency(task.urgency);
    out.push_back(static_cast<float>(task.deadline_step - t) * inv_standard);
  }

  if (const Task* held = self.task_id >= 0 ? env.find_task(self.task_id) : nullptr) {
    offset(s.clinic_cell(held->target_clinic));
    out.push_back(static_cast<float>(held->deadline_step - t) * inv_standard);
    urgency(held->urgency);
  } else {
    out.insert(out.end(), 6, 0.0f);
  }

  const int depot = nearest_by_search(at, s.depots());
  offset(s.depot_cell(depot));
  offset(s.clinic_cell(nearest_by_search(at, s.clinics())));

  const int active = static_cast<int>(env.active_tasks().size());
  const int pending_count = static_cast<int>(pending_tasks.size());
  out.push_back(static_cast<float>(active) / static_cast<float>(config.max_active));
  out.push_back(active > 0 ? static_cast<float>(pending_count) / static_cast<float>(active) : 0.0f);
  out.push_back(static_cast<float>(t) * inv_max_steps);
  if (config.obs_mission_progress) {
    out.push_back(static_cast<float>(env.metrics().delivered + active - pending_count) /
                  static_cast<float>(config.tasks_to_complete));
  }
  if (config.obs_depot_flag) {
    bool waits = false;
    for (const Task* task : pending_tasks) waits |= task->source_depot == depot;
    out.push_back(waits ? 1.0f : 0.0f);
  }
  return out;
}

// Plays episodes (random actions, or the seek heuristic with random moves mixed in) and
// compares every UAV's observation with the reference after every step.
void expect_reference_observations(const EnvConfig& config,
                                   std::shared_ptr<const Scenario> scenario, int episodes) {
  Env env(config, std::move(scenario));
  const int n = env.fleet_size();
  const int size = env.observation_size();
  std::vector<float> all(static_cast<size_t>(n) * size);
  std::vector<int8_t> actions(n);
  std::vector<float> rewards(n);
  Rng policy(31);
  int compared = 0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(500 + e);
    const bool seek = e % 2 == 1;
    while (true) {
      env.write_observations(all);
      for (int i = 0; i < n; ++i) {
        const std::vector<float> expected = reference_observation(env, i);
        ASSERT_EQ(static_cast<int>(expected.size()), size);
        ASSERT_EQ(std::memcmp(expected.data(), all.data() + static_cast<size_t>(i) * size,
                              sizeof(float) * size),
                  0)
            << "N = " << n << ", k = " << config.obs_pending_tasks << ", episode " << e << ", step "
            << env.step_count() << ", UAV " << i;
      }
      ++compared;
      if (env.done()) break;
      if (seek) {
        envtest::seek_policy(env, actions);
        for (auto& a : actions) {
          if (policy.uniform() < 0.3) a = static_cast<int8_t>(policy.below(kActionCount));
        }
      } else {
        envtest::random_policy(policy, actions);
      }
      env.step(actions, rewards);
    }
  }
  EXPECT_GT(compared, episodes);
}

TEST(ObservationReference, FleetsAndPendingCountsMatchBitForBit) {
  for (int n : {1, 2, 3, 7, 8, 9, 16, 31, 32, 33, 40}) {
    for (int k : {0, 1, 2, 3}) {
      EnvConfig c;  // Brussels
      c.fleet_size = n;
      c.obs_pending_tasks = k;
      c.arrival_rate = 0.5;
      c.comm_relay = n % 2 == 1;
      c.comm_range_m = 1200.0;
      expect_reference_observations(c, Scenario::load(c), n > 16 ? 1 : 3);
    }
  }
}

TEST(ObservationReference, OptionalBlocksAndOffsetsMatchBitForBit) {
  EnvConfig c;
  c.obs_pending_tasks = 2;
  c.obs_mission_progress = true;
  c.obs_depot_flag = true;
  c.obs_offsets = ObsOffsets::kSteps;
  c.arrival_rate = 0.4;
  c.tasks_to_complete = 4;
  c.wind_down = false;
  expect_reference_observations(c, Scenario::load(c), 4);
  c.obs_pending_tasks = 1;
  c.obs_offsets = ObsOffsets::kGrid;
  expect_reference_observations(c, Scenario::load(c), 4);
}

// Depots and clinics placed so that many cells are equally far from two of them: ties go
// to the lower index in the lookups, the pending tasks and the depot flag alike.
TEST(ObservationReference, ScenariosWithTiesMatchBitForBit) {
  EnvConfig c = envtest::quiet_config(6);
  c.arrival_rate = 0.6;
  c.consumption = 0.3;
  c.obs_pending_tasks = 1;
  c.obs_depot_flag = true;
  const std::vector<Cell> depots = {{10, 10}, {20, 20}, {10, 20}};
  const std::vector<Cell> clinics = {{15, 15}, {5, 15}, {25, 15}, {15, 5}};
  c.depots = static_cast<int>(depots.size());
  c.clinics = static_cast<int>(clinics.size());
  const auto scenario =
      Scenario::from_csv(envtest::scenario_csv(c, depots, clinics), "ties.csv", c);
  expect_reference_observations(c, scenario, 4);
  c.obs_pending_tasks = 3;
  expect_reference_observations(c, scenario, 2);
}

// The scenario's per-cell nearest depot and clinic equal a direct search for every cell.
TEST(ObservationReference, NearestFacilityLookupsEqualTheSearchInEveryCell) {
  EnvConfig c = envtest::quiet_config(1);
  const std::vector<std::pair<std::vector<Cell>, std::vector<Cell>>> layouts = {
      {{{10, 10}, {20, 20}, {10, 20}}, {{15, 15}, {5, 15}, {25, 15}, {15, 5}}},
      {{{0, 0}, {29, 29}}, {{0, 29}, {29, 0}, {14, 15}, {15, 14}}},
      {{{5, 5}}, {{7, 5}, {5, 7}, {3, 5}, {5, 3}}},
  };
  for (const auto& [depots, clinics] : layouts) {
    c.depots = static_cast<int>(depots.size());
    c.clinics = static_cast<int>(clinics.size());
    const auto s = Scenario::from_csv(envtest::scenario_csv(c, depots, clinics), "t.csv", c);
    for (int y = 0; y < s->height(); ++y) {
      for (int x = 0; x < s->width(); ++x) {
        EXPECT_EQ(s->nearest_depot({x, y}), nearest_by_search({x, y}, s->depots()));
        EXPECT_EQ(s->nearest_clinic({x, y}), nearest_by_search({x, y}, s->clinics()));
      }
    }
  }
  const auto brussels = Scenario::load(EnvConfig{});
  for (int y = 0; y < brussels->height(); ++y) {
    for (int x = 0; x < brussels->width(); ++x) {
      EXPECT_EQ(brussels->nearest_depot({x, y}), nearest_by_search({x, y}, brussels->depots()));
      EXPECT_EQ(brussels->nearest_clinic({x, y}), nearest_by_search({x, y}, brussels->clinics()));
    }
  }
}

}  // namespace
}  // namespace uavmarl
