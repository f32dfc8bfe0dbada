// The bounds of core/env/observation_bounds.h: one per float of the observation and of the
// global state, finite, holding 0, and never left by any value the writers produce over
// random and delivering episodes, in every layout (offsets in cells, more pending tasks,
// the optional blocks, with and without the wind-down) and with short deadlines that make
// held tasks late. tests/python/test_compat.py checks the Python spaces built from them.
#include "core/env/observation_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/env/global_state.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::World;

std::vector<EnvConfig> layouts() {
  EnvConfig base = envtest::quiet_config(4);
  base.arrival_rate = 0.4;
  base.consumption = 0.1;
  base.max_steps = 120;
  std::vector<EnvConfig> out(6, base);
  out[1].obs_offsets = ObsOffsets::kSteps;
  out[1].obs_pending_tasks = 3;
  out[2].obs_mission_progress = true;
  out[2].obs_depot_flag = true;
  out[2].tasks_to_complete = 3;
  out[3].obs_mission_progress = true;
  out[3].wind_down = false;
  out[3].tasks_to_complete = 2;
  out[4].deadline_steps = {1, 2, 3};  // late held tasks
  out[5].fleet_size = 1;
  return out;
}

void expect_inside(const FloatBounds& bounds, const std::vector<float>& values,
                   const std::string& what) {
  ASSERT_EQ(values.size(), bounds.low.size()) << what;
  for (size_t j = 0; j < values.size(); ++j) {
    ASSERT_GE(values[j], bounds.low[j]) << what << " float " << j;
    ASSERT_LE(values[j], bounds.high[j]) << what << " float " << j;
  }
}

TEST(ObservationBounds, OnePerFloatFiniteAndHoldingZero) {
  for (const EnvConfig& c : layouts()) {
    const FloatBounds obs = observation_bounds(c);
    const FloatBounds state = global_state_bounds(c);
    EXPECT_EQ(static_cast<int>(obs.low.size()), Env::observation_size(c));
    EXPECT_EQ(obs.high.size(), obs.low.size());
    EXPECT_EQ(static_cast<int>(state.low.size()), global_state_size(c));
    EXPECT_EQ(state.high.size(), state.low.size());
    for (const FloatBounds* b : {&obs, &state}) {
      for (size_t j = 0; j < b->low.size(); ++j) {
        EXPECT_TRUE(std::isfinite(b->low[j]) && std::isfinite(b->high[j])) << j;
        EXPECT_LE(b->low[j], 0.0f) << j;
        EXPECT_GE(b->high[j], 0.0f) << j;
        EXPECT_LT(b->low[j], b->high[j]) << j;
      }
    }
  }
}

TEST(ObservationBounds, TheDefaultsFirstFloats) {
  const EnvConfig c;  // 30 x 30, deadlines 5, 10, 20, 200 steps
  const FloatBounds b = observation_bounds(c);
  const float inv_w = 1.0f / 30.0f;
  EXPECT_EQ(b.low[0], 0.0f);
  EXPECT_EQ(b.high[0], 29.0f * inv_w);  // x
  EXPECT_EQ(b.low[5], -29.0f * inv_w);  // the first other's dx
  const int held = 5 + 3 * (c.fleet_size - 1) + 9;
  EXPECT_EQ(b.low[held + 2], static_cast<float>(5 - 200) * (1.0f / 20.0f));  // late
  EXPECT_EQ(b.high[held + 2], 1.0f);  // a fresh standard task: 20 / 20
}

TEST(ObservationBounds, NoEpisodeLeavesThem) {
  bool late = false;
  int layout = 0;
  for (const EnvConfig& c : layouts()) {
    const FloatBounds obs = observation_bounds(c);
    const FloatBounds state = global_state_bounds(c);
    const int held_remaining = 5 + 3 * (c.fleet_size - 1) + 9 * c.obs_pending_tasks + 2;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      World w(c, {envtest::kDepot0, envtest::kDepot1}, {envtest::kClinic0, envtest::kClinic1},
              seed);
      Rng rng(seed);
      std::vector<int8_t> actions(c.fleet_size);
      std::vector<float> values(obs.low.size()), global(state.low.size());
      for (bool done = false;; done = w.step(std::span<const int8_t>(actions)).done()) {
        for (int i = 0; i < c.fleet_size; ++i) {
          values = w.observation(i);
          const std::string what = "layout " + std::to_string(layout) + " seed " +
                                   std::to_string(seed) + " step " +
                                   std::to_string(w.env.step_count()) + " UAV " + std::to_string(i);
          expect_inside(obs, values, what + " observation");
          late = late || values[held_remaining] < 0.0f;
          write_global_state(w.env, i, global.data());
          expect_inside(state, global, what + " state");
        }
        if (done) break;  // the last observation checked too
        // Odd seeds deliver, even ones wander.
        if (seed % 2) {
          envtest::seek_policy(w.env, actions);
        } else {
          envtest::random_policy(rng, actions);
        }
      }
    }
    ++layout;
  }
  EXPECT_TRUE(late) << "no held task went late: the negative bound was not exercised";
}

}  // namespace
}  // namespace uavmarl
