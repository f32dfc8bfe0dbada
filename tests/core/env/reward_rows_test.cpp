// The return split by reward row and the behaviour counters (core/env/RULES.md section 8):
// the rows add up to every step's rewards and to the episode return; the counters match
// an episode scripted by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "tests/core/env/env_test_helpers.h"

namespace uavmarl::envtest {
namespace {

double rows_of(const Env& env, int uav) {
  const auto rows =
      env.step_reward_rows().subspan(static_cast<size_t>(uav) * kRewardRowCount, kRewardRowCount);
  return std::accumulate(rows.begin(), rows.end(), 0.0);
}

TEST(RewardRows, AddUpToEveryRewardAndToTheReturn) {
  for (const Shaping shaping : {Shaping::kTable, Shaping::kPotential}) {
    EnvConfig c;  // arrivals, restocks, deaths: every row gets used
    c.fleet_size = 6;
    c.arrival_rate = 0.3;
    c.reward.shaping = shaping;
    const auto scenario = Scenario::load(c);
    Env env(c, scenario);
    Rng rng(7);
    std::vector<int8_t> actions(c.fleet_size);
    std::vector<float> rewards(c.fleet_size);
    for (int episode = 0; episode < 6; ++episode) {
      env.reset(100 + episode);
      while (!env.done()) {
        if (episode % 2 == 0) {
          seek_policy(env, actions);
        } else {
          random_policy(rng, actions);
        }
        env.step(actions, rewards);
        for (int i = 0; i < c.fleet_size; ++i) {
          ASSERT_FLOAT_EQ(static_cast<float>(rows_of(env, i)), rewards[i]);
        }
      }
      const EpisodeMetrics& m = env.metrics();
      const double sum = std::accumulate(m.reward_by_row.begin(), m.reward_by_row.end(), 0.0);
      EXPECT_NEAR(sum, m.episode_return, 1e-9 * (1.0 + std::abs(m.episode_return)));
    }
  }
}

TEST(BehaviourCounters, MatchAScriptedEpisode) {
  World w(quiet_config(2));
  w.place(1, kOpen);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});    // t = 1: UAV 0 picks up at depot 0 (payload 5 -> 4)
  w.step({kStay, kNorth});   // t = 2: UAV 0 refills; UAV 1 moves
  w.step({kNorth, kSouth});  // t = 3: UAV 1 undoes its move
  w.step({kSouth, kSouth});  // t = 4: UAV 0 undoes its move; UAV 1 keeps going
  // t = 5 undoes UAV 0's move again; t = 9: delivered at clinic 0.
  for (int k = 0; k < 5; ++k) w.step({kNorth, kStay});
  const EpisodeMetrics& m = w.env.metrics();
  EXPECT_EQ(m.pickups, 1);
  EXPECT_EQ(m.refills, 1);
  EXPECT_EQ(m.undo_moves, 3);  // UAV 1 at t = 3, UAV 0 at t = 4 and t = 5
  EXPECT_EQ(m.delivered, 1);
  // UAV 0 holds from t = 1 to t = 8 (it delivers in step 9); UAV 1 never.
  EXPECT_EQ(m.holding_steps, 8);
  // Stays: UAV 0 at t = 1, 2; UAV 1 at t = 1 and t = 5..9.
  EXPECT_EQ(m.idle_steps, 2 + 6);
  EXPECT_EQ(w.env.uavs()[0].delivered, 1);
  EXPECT_EQ(w.env.uavs()[1].delivered, 0);
}

TEST(BehaviourCounters, DeliveriesPerUavAtTheEnd) {
  EnvConfig c = quiet_config(2);
  c.tasks_to_complete = 1;
  World w(c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});
  StepResult r;
  for (int k = 0; k < 5; ++k) r = w.step({kNorth, kStay});
  ASSERT_TRUE(r.success);
  EXPECT_EQ(w.env.metrics().delivered_per_uav_min, 0);
  EXPECT_EQ(w.env.metrics().delivered_per_uav_max, 1);
}

TEST(MissionProgressObservation, DeliveredAndHeldOverTheQuota) {
  EnvConfig c = quiet_config(2);
  c.obs_mission_progress = true;
  c.tasks_to_complete = 4;
  World w(c);
  EXPECT_EQ(w.env.observation_size(), Env::observation_size(quiet_config(2)) + 1);
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay, kStay});
  EXPECT_FLOAT_EQ(w.observation(1).back(), 1.0f / 4.0f);  // UAV 0 holds one
  for (int k = 0; k < 5; ++k) w.step({kNorth, kStay});
  EXPECT_FLOAT_EQ(w.observation(0).back(), 1.0f / 4.0f);  // one delivered, none held
}

}  // namespace
}  // namespace uavmarl::envtest
