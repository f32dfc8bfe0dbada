// The centralised critic's global state (core/env/global_state.h): its size, the value of
// every slot in a hand-built state (UAVs in id order, tasks in creation order relative to
// the chosen UAV, the held flag, zero-filled slots, the time), and that it writes exactly
// global_state_size floats; and that a VecEnv's centralised inputs are each agent's
// observation followed by its global state, a timed-out episode's last ones included.
#include "core/env/global_state.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/env/vec_env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kClinic1;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

constexpr float kInvW = 1.0f / 30.0f;  // grid width = height = 30

TEST(GlobalStateSize, IsFivePerUavTenPerTaskSlotAndTheTime) {
  for (int n : {1, 2, 8}) {
    for (int m : {1, 10}) {
      EnvConfig c = quiet_config(n);
      c.max_active = m;
      EXPECT_EQ(global_state_size(c), 5 * n + 10 * m + 1) << n << " " << m;
    }
  }
}

std::vector<float> global_state(const World& w, int uav) {
  const int size = global_state_size(w.config);
  std::vector<float> out(static_cast<size_t>(size) + 4, 12345.0f);  // sentinels after
  write_global_state(w.env, uav, out.data());
  for (size_t j = size; j < out.size(); ++j) EXPECT_EQ(out[j], 12345.0f) << "wrote past the end";
  out.resize(size);
  return out;
}

TEST(GlobalState, EveryUavThenTasksInCreationOrderRelativeToTheUavThenTime) {
  EnvConfig c = quiet_config(2);
  c.max_active = 3;
  World w(c);
  w.place(0, kDepot0, 5);
  w.place(1, kOpen, 2);
  w.uav(1).battery_wh = 125.0;
  const int urgent = w.env.inject_task(1, Urgency::kUrgent);      // from depot 1, deadline 10
  const int standard = w.env.inject_task(0, Urgency::kStandard);  // from depot 0, deadline 20
  w.step({kStay, kStay});  // UAV 0, on depot 0, picks up the standard task; t = 1
  ASSERT_EQ(w.env.uavs()[0].task_id, standard);
  ASSERT_EQ(w.env.uavs()[1].task_id, -1);
  ASSERT_EQ(w.env.step_count(), 1);

  const std::vector<float> g = global_state(w, 1);
  ASSERT_EQ(g.size(), 2u * 5 + 3 * 10 + 1);
  const auto& uavs = w.env.uavs();
  // UAV 0 at the depot, holding; UAV 1 in the open, 2 units, a quarter of its battery.
  const float expected_uavs[10] = {5 * kInvW,
                                   5 * kInvW,
                                   static_cast<float>(uavs[0].payload) / 5.0f,
                                   1.0f,
                                   static_cast<float>(uavs[0].battery_wh / 500.0),
                                   12 * kInvW,
                                   12 * kInvW,
                                   2.0f / 5.0f,
                                   0.0f,
                                   0.25f};
  for (int j = 0; j < 10; ++j) EXPECT_FLOAT_EQ(g[j], expected_uavs[j]) << "uav slot " << j;
  ASSERT_EQ(w.env.active_tasks()[0].id, urgent);
  // Relative to UAV 1 at (12, 12): depot 1 (24, 24) -> clinic 1 (24, 19), urgent, 9 of
  // the standard 20 steps left, pending; then depot 0 (5, 5) -> clinic 0 (5, 10),
  // standard, 19 / 20 left, held; then an empty slot.
  const float expected_tasks[30] = {1,
                                    (kDepot1.x - 12) * kInvW,
                                    (kDepot1.y - 12) * kInvW,
                                    (kClinic1.x - 12) * kInvW,
                                    (kClinic1.y - 12) * kInvW,
                                    0,
                                    1,
                                    0,
                                    9.0f / 20.0f,
                                    0,
                                    1,
                                    (kDepot0.x - 12) * kInvW,
                                    (kDepot0.y - 12) * kInvW,
                                    (kClinic0.x - 12) * kInvW,
                                    (kClinic0.y - 12) * kInvW,
                                    0,
                                    0,
                                    1,
                                    19.0f / 20.0f,
                                    1,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0};
  for (int j = 0; j < 30; ++j) EXPECT_FLOAT_EQ(g[10 + j], expected_tasks[j]) << "task slot " << j;
  EXPECT_FLOAT_EQ(g[40], 1.0f / 200.0f);  // t / max_steps

  // Relative to UAV 0 only the task offsets change.
  const std::vector<float> g0 = global_state(w, 0);
  for (int j = 0; j < 10; ++j) EXPECT_EQ(g0[j], g[j]);
  EXPECT_FLOAT_EQ(g0[11], (kDepot1.x - 5) * kInvW);
  EXPECT_FLOAT_EQ(g0[14], (kClinic1.y - 5) * kInvW);
  EXPECT_FLOAT_EQ(g0[21], 0.0f);  // the held task's source: UAV 0 stands on it
  EXPECT_FLOAT_EQ(g0[24], (kClinic0.y - 5) * kInvW);
  for (int j = 15; j < 20; ++j) EXPECT_EQ(g0[10 + j], g[10 + j]);
}

TEST(GlobalState, NoTasksLeavesEveryTaskSlotZero) {
  EnvConfig c = quiet_config(3);
  World w(c);
  const std::vector<float> g = global_state(w, 2);
  ASSERT_EQ(g.size(), 3u * 5 + 10 * 10 + 1);
  for (int j = 15; j < 115; ++j) EXPECT_EQ(g[j], 0.0f) << j;
  EXPECT_EQ(g[115], 0.0f);                                    // t = 0
  for (int i = 0; i < 3; ++i) EXPECT_EQ(g[5 * i + 4], 1.0f);  // full batteries
}

TEST(GlobalState, AFullTaskListFillsEverySlot) {
  EnvConfig c = quiet_config(1);
  c.max_active = 2;
  World w(c);
  ASSERT_GE(w.env.inject_task(0, Urgency::kCritical), 0);
  ASSERT_GE(w.env.inject_task(1, Urgency::kCritical), 0);
  ASSERT_EQ(w.env.inject_task(0, Urgency::kCritical), -1);
  const std::vector<float> g = global_state(w, 0);
  ASSERT_EQ(g.size(), 5u + 20 + 1);
  EXPECT_EQ(g[5], 1.0f);
  EXPECT_EQ(g[15], 1.0f);
  EXPECT_EQ(g[10], 1.0f);  // critical
  EXPECT_FLOAT_EQ(g[13], 5.0f / 20.0f);
}

TEST(VecEnvCentralisedInputs, AreTheObservationThenTheGlobalStateFinalOnesIncluded) {
  EnvConfig config;
  config.fleet_size = 3;
  config.max_steps = 7;  // episodes end within the steps below: final inputs are written
  const auto scenario = Scenario::load(config);
  VecEnv envs(config, scenario, 2, 11);
  envs.enable_centralised_inputs();
  envs.reset();
  const int obs = envs.observation_size(), size = envs.centralised_input_size();
  ASSERT_EQ(size, obs + global_state_size(config));
  std::vector<float> expected(size);
  std::vector<int8_t> actions(envs.agents(), kEast);
  bool saw_time_out = false;
  for (int t = 0; t < 10; ++t) {
    for (int k = 0; k < envs.num_envs(); ++k) {
      for (int i = 0; i < config.fleet_size; ++i) {
        const size_t agent = static_cast<size_t>(k) * config.fleet_size + i;
        const float* row = envs.centralised_inputs().data() + agent * size;
        const float* own = envs.observations().data() + agent * obs;
        write_global_state(envs.env(k), i, expected.data());
        for (int j = 0; j < obs; ++j) ASSERT_EQ(row[j], own[j]) << t << " " << agent << " " << j;
        for (int j = 0; j < size - obs; ++j) ASSERT_EQ(row[obs + j], expected[j]) << t << " " << j;
      }
    }
    envs.step(actions);
    if (envs.truncated()[0]) {  // the final inputs hold the ended episode's last state
      saw_time_out = true;
      const float* final_row = envs.final_centralised_inputs().data();
      const float* final_obs = envs.final_observations().data();
      for (int j = 0; j < obs; ++j) ASSERT_EQ(final_row[j], final_obs[j]);
      EXPECT_FLOAT_EQ(final_row[size - 1], 1.0f);                  // t / max_steps at the time-out
      EXPECT_FLOAT_EQ(envs.centralised_inputs()[size - 1], 0.0f);  // the next episode's start
    }
  }
  EXPECT_TRUE(saw_time_out);
}

}  // namespace
}  // namespace uavmarl
