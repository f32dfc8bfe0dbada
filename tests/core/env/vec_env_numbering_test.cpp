// core/env/RULES.md section 8 and core/env/episode_seeds.h: the one batch runner numbers its
// episodes per environment (training) or as `uavmarl eval` does (evaluation numbering), both
// by the one seed rule; without auto-reset an ended episode stays ended until reset_env; an
// observer sees every episode start and every step before a finished episode resets.
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <map>
#include <stdexcept>
#include <vector>

#include "core/env/episode_seeds.h"
#include "core/env/vec_env.h"
#include "core/random/rng.h"

namespace uavmarl {
namespace {

EnvConfig short_config() {
  EnvConfig c;  // Brussels, the defaults
  c.fleet_size = 2;
  c.max_steps = 7;
  return c;
}

// Steps every environment with random actions until each has finished EPISODES episodes;
// returns, per episode number, the seed its metrics carry.
std::map<uint64_t, uint64_t> played_seeds(VecEnv& vec, int episodes) {
  std::map<uint64_t, uint64_t> seeds;
  std::vector<int8_t> actions(vec.agents());
  Rng policy(3);
  std::vector<int> finished(vec.num_envs(), 0);
  bool more = true;
  while (more) {
    for (int8_t& a : actions) a = static_cast<int8_t>(policy.below(kActionCount));
    vec.step(actions);
    more = false;
    for (int k = 0; k < vec.num_envs(); ++k) {
      if (vec.terminated()[k] || vec.truncated()[k]) {
        seeds[vec.finished_episode(k)] = vec.finished_metrics(k).seed;
        ++finished[k];
      }
      more |= finished[k] < episodes;
    }
  }
  return seeds;
}

TEST(VecEnvNumbering, EvaluationNumberingPlaysTheEvaluationEpisodesRoundRobin) {
  const EnvConfig c = short_config();
  constexpr int kEnvs = 3;
  constexpr uint64_t kSeed = 41;
  VecEnv vec(c, Scenario::load(c), VecEnvOptions{kEnvs, kSeed, EpisodeNumbering::kEvaluation});
  vec.reset();
  for (int k = 0; k < kEnvs; ++k) EXPECT_EQ(vec.episode(k), static_cast<uint64_t>(k));
  const auto seeds = played_seeds(vec, 2);
  // Environment k played k, k + 3: episodes 0 to 5, each with the evaluation seed.
  for (uint64_t e = 0; e < 6; ++e) {
    ASSERT_EQ(seeds.count(e), 1u) << "episode " << e;
    EXPECT_EQ(seeds.at(e), evaluation_episode_seed(kSeed, e));
  }
}

TEST(VecEnvNumbering, PerEnvironmentNumberingSeedsEnvironmentKsEpisodeJWithStreamK) {
  const EnvConfig c = short_config();
  VecEnv vec(c, Scenario::load(c), VecEnvOptions{2, 7, EpisodeNumbering::kPerEnvironment});
  vec.reset();
  std::vector<int8_t> actions(vec.agents(), kStay);
  std::vector<uint64_t> next(2, 1);
  for (int step = 0; step < 30; ++step) {
    vec.step(actions);
    for (int k = 0; k < 2; ++k) {
      if (!vec.terminated()[k] && !vec.truncated()[k]) continue;
      EXPECT_EQ(vec.episode(k), next[k]);
      EXPECT_EQ(vec.env(k).metrics().seed, episode_seed(7, k, next[k]));
      EXPECT_EQ(vec.episode_seed(k, next[k]), derive_seed(7, k, next[k]));
      ++next[k];
    }
  }
  EXPECT_GT(next[0], 2u);
}

TEST(VecEnvNumbering, WithoutAutoResetAnEndedEpisodeWaitsForResetEnv) {
  const EnvConfig c = short_config();
  VecEnv vec(c, Scenario::load(c),
             VecEnvOptions{2, 5, EpisodeNumbering::kEvaluation, /*auto_reset=*/false});
  vec.reset();
  std::vector<int8_t> actions(vec.agents(), kStay);
  for (int step = 0; step < c.max_steps; ++step) vec.step(actions);
  ASSERT_TRUE(vec.truncated()[0] && vec.truncated()[1]);
  EXPECT_TRUE(vec.env(0).done());
  const uint64_t serial = vec.episode_serial(0);
  EXPECT_THROW(vec.step(actions), std::logic_error);
  EXPECT_EQ(vec.env(1).step_count(), c.max_steps);  // the refused step stepped nothing
  vec.reset_env(0, 4);
  vec.reset_env(1, 9);
  EXPECT_EQ(vec.episode_serial(0), serial + 1);
  EXPECT_EQ(vec.env(0).metrics().seed, evaluation_episode_seed(5, 4));
  EXPECT_EQ(vec.truncated()[0], 0);
  EXPECT_NO_THROW(vec.step(actions));
  EXPECT_THROW(vec.reset_env(2, 0), std::out_of_range);
}

struct CountingObserver : EpisodeObserver {
  std::vector<int> starts, steps, last_step_seen;
  explicit CountingObserver(int envs) : starts(envs), steps(envs), last_step_seen(envs) {}
  void episode_started(int k, const Env& env) override {
    ++starts[k];
    EXPECT_EQ(env.step_count(), 0);
  }
  void stepped(int k, const Env& env) override {
    ++steps[k];
    last_step_seen[k] = env.step_count();
  }
};

TEST(VecEnvNumbering, TheObserverSeesEveryStartAndTheLastStepBeforeTheReset) {
  const EnvConfig c = short_config();
  VecEnv vec(c, Scenario::load(c), VecEnvOptions{2, 1});
  CountingObserver observer(2);
  vec.set_observer(&observer);
  vec.reset();
  std::vector<int8_t> actions(vec.agents(), kStay);
  tbb::task_arena two(2);
  two.execute([&] {
    for (int step = 0; step < c.max_steps; ++step) vec.step(actions);
  });
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(observer.starts[k], 2);  // reset, then the auto-reset after max_steps
    EXPECT_EQ(observer.steps[k], c.max_steps);
    EXPECT_EQ(observer.last_step_seen[k], c.max_steps);  // seen before the reset
  }
}

}  // namespace
}  // namespace uavmarl
