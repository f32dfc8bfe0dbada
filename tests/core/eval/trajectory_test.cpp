// The observation layout a recording describes (trajectory.h): its blocks tile the whole
// observation, whatever obs.pending_tasks and obs.mission_progress make it, and a
// recording sizes itself from the Env it records.
#include <gtest/gtest.h>

#include <string>

#include "core/env/env.h"
#include "core/eval/trajectory.h"

namespace uavmarl {
namespace {

// The end offset of the last block, "... name A:B (...)".
int layout_end(const std::string& layout) {
  int end = -1;
  for (size_t at = layout.find(':'); at != std::string::npos; at = layout.find(':', at + 1)) {
    end = std::stoi(layout.substr(at + 1));
  }
  return end;
}

TEST(ObservationLayout, TilesTheObservationForEveryWidth) {
  for (const int fleet : {1, 2, 8}) {
    for (const int pending : {0, 1, 3}) {
      for (const bool progress : {false, true}) {
        EnvConfig config;
        config.fleet_size = fleet;
        config.obs_pending_tasks = pending;
        config.obs_mission_progress = progress;
        const std::string layout = observation_layout(config);
        SCOPED_TRACE(layout);
        EXPECT_EQ(layout_end(layout), Env::observation_size(config));
        EXPECT_TRUE(layout.starts_with("own 0:5 "));
        EXPECT_EQ(layout.find("mission_progress") != std::string::npos, progress);
        const int others_end = 5 + 3 * (fleet - 1);
        EXPECT_NE(layout.find("others 5:" + std::to_string(others_end)), std::string::npos);
        EXPECT_NE(layout.find("pending " + std::to_string(others_end) + ":" +
                              std::to_string(others_end + 9 * pending)),
                  std::string::npos);
      }
    }
  }
}

TEST(Trajectory, BeginSizesFromTheEnvAndClearsAnEarlierEpisode) {
  EnvConfig config;
  config.fleet_size = 3;
  config.obs_pending_tasks = 2;
  Env env(config, Scenario::load(config));
  env.reset(7);
  Trajectory trajectory;
  trajectory.begin(env);
  std::vector<float> observations(3 * env.observation_size());
  std::vector<int8_t> actions(3, kStay);
  std::vector<float> rewards(3);
  env.write_observations(observations);
  trajectory.record_decision(env, observations, actions);
  const StepResult end = env.step(actions, rewards);
  trajectory.record_outcome(env, rewards);
  trajectory.record_end(env, end);
  EXPECT_EQ(trajectory.steps, 1);
  EXPECT_EQ(trajectory.observation_size, env.observation_size());
  EXPECT_EQ(trajectory.clinics, static_cast<int>(env.scenario().clinics().size()));
  EXPECT_EQ(trajectory.observations, observations);
  EXPECT_EQ(trajectory.reward_rows.size(), 3u * kRewardRowCount);
  EXPECT_EQ(trajectory.inventory.size(), static_cast<size_t>(trajectory.clinics));
  EXPECT_EQ(trajectory.final_state.step, 1);
  EXPECT_EQ(trajectory.final_state.positions.size(), 6u);
  EXPECT_GE(trajectory.observations.capacity(),
            static_cast<size_t>(config.max_steps) * 3 * env.observation_size());

  env.reset(8);
  trajectory.begin(env);
  EXPECT_EQ(trajectory.steps, 0);
  EXPECT_TRUE(trajectory.observations.empty());
  EXPECT_TRUE(trajectory.final_state.positions.empty());
  EXPECT_TRUE(trajectory.tasks.empty());
}

}  // namespace
}  // namespace uavmarl
