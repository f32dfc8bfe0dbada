// core/env/RULES.md section 8 (determinism): an episode is a pure function of (config, seed,
// actions); VecEnv gives the same bits whatever the thread count; environment k's
// episode e is seeded derive_seed(seed, k, e).
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cstring>
#include <set>
#include <tuple>
#include <vector>

#include "core/env/env.h"
#include "core/env/vec_env.h"
#include "core/random/rng.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

bool same_bits(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

EnvConfig busy_config(int fleet) {
  EnvConfig c;  // Brussels
  c.fleet_size = fleet;
  c.arrival_rate = 0.3;
  c.comm_relay = true;
  return c;
}

// One episode of `env` from `seed` under random actions from `action_seed`; returns every
// observation and reward in order.
std::vector<float> trace(Env& env, uint64_t seed, uint64_t action_seed) {
  const int n = env.fleet_size();
  std::vector<float> out;
  std::vector<float> obs(static_cast<size_t>(n) * env.observation_size());
  std::vector<int8_t> actions(n);
  std::vector<float> rewards(n);
  Rng policy(action_seed);
  env.reset(seed);
  env.write_observations(obs);
  out.insert(out.end(), obs.begin(), obs.end());
  while (!env.done()) {
    envtest::random_policy(policy, actions);
    const StepResult r = env.step(actions, rewards);
    env.write_observations(obs);
    out.insert(out.end(), rewards.begin(), rewards.end());
    out.insert(out.end(), obs.begin(), obs.end());
    out.push_back(r.terminated ? 1.0f : 0.0f);
    out.push_back(r.truncated ? 1.0f : 0.0f);
  }
  const EpisodeMetrics& m = env.metrics();
  out.push_back(static_cast<float>(m.episode_return));
  out.push_back(static_cast<float>(m.mission_time_s));
  out.push_back(static_cast<float>(m.delivered));
  out.push_back(static_cast<float>(m.tasks_created));
  return out;
}

TEST(Determinism, SameSeedSameBits) {
  const EnvConfig c = busy_config(8);
  const auto scenario = Scenario::load(c);
  Env a(c, scenario);
  Env b(c, scenario);
  for (uint64_t seed : {0ull, 1ull, 42ull, 0xdeadbeefull}) {
    const auto ta = trace(a, seed, 7);
    const auto tb = trace(b, seed, 7);
    EXPECT_TRUE(same_bits(std::span<const float>(ta), std::span<const float>(tb)))
        << "seed " << seed;
    EXPECT_TRUE(same_bits(a.rng().state(), b.rng().state()));
  }
}

TEST(Determinism, ResetReplaysAnEpisodeWhateverCameBefore) {
  const EnvConfig c = busy_config(4);
  Env env(c, Scenario::load(c));
  const auto first = trace(env, 123, 9);
  trace(env, 456, 10);  // another episode in between
  trace(env, 789, 11);
  const auto again = trace(env, 123, 9);
  EXPECT_TRUE(same_bits(std::span<const float>(first), std::span<const float>(again)));
  Env fresh(c, Scenario::load(c));
  const auto other = trace(fresh, 123, 9);
  EXPECT_TRUE(same_bits(std::span<const float>(first), std::span<const float>(other)));
}

TEST(Determinism, DifferentSeedsGiveDifferentEpisodes) {
  const EnvConfig c = busy_config(4);
  Env env(c, Scenario::load(c));
  const auto a = trace(env, 1, 9);
  const auto b = trace(env, 2, 9);
  EXPECT_FALSE(same_bits(std::span<const float>(a), std::span<const float>(b)));
}

TEST(Determinism, DeriveSeedIsDistinctPerStream) {
  std::set<uint64_t> seen;
  for (uint64_t seed : {0ull, 1ull}) {
    for (uint64_t k = 0; k < 16; ++k) {
      for (uint64_t e = 0; e < 16; ++e) seen.insert(derive_seed(seed, k, e));
    }
  }
  EXPECT_EQ(seen.size(), 2u * 16 * 16);
}

// Steps a VecEnv inside an arena of `threads` threads, returning every output's bits.
std::vector<float> vec_trace(int threads, int steps) {
  EnvConfig c = busy_config(4);
  c.max_steps = 37;  // episodes end and reset inside the run
  c.tasks_to_complete = 3;
  std::vector<float> out;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    VecEnv vec(c, Scenario::load(c), 16, 2024);
    vec.reset();
    std::vector<int8_t> actions(vec.agents());
    Rng policy(31);
    out.insert(out.end(), vec.observations().begin(), vec.observations().end());
    for (int s = 0; s < steps; ++s) {
      envtest::random_policy(policy, actions);
      vec.step(actions);
      out.insert(out.end(), vec.observations().begin(), vec.observations().end());
      out.insert(out.end(), vec.rewards().begin(), vec.rewards().end());
      for (int k = 0; k < vec.num_envs(); ++k) {
        out.push_back(vec.terminated()[k]);
        out.push_back(vec.truncated()[k]);
        if (vec.terminated()[k] || vec.truncated()[k]) {
          const size_t block = static_cast<size_t>(vec.fleet_size()) * vec.observation_size();
          const auto fin = vec.final_observations().subspan(k * block, block);
          out.insert(out.end(), fin.begin(), fin.end());
          out.push_back(static_cast<float>(vec.finished_metrics(k).episode_return));
        }
      }
    }
  });
  return out;
}

TEST(Determinism, VecEnvSameBitsWithOneOrTwoThreads) {
  const auto one = vec_trace(1, 300);
  const auto two = vec_trace(2, 300);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_TRUE(same_bits(std::span<const float>(one), std::span<const float>(two)));
  const auto again = vec_trace(2, 300);
  EXPECT_TRUE(same_bits(std::span<const float>(two), std::span<const float>(again)));
}

TEST(Determinism, VecEnvEpisodeEOfEnvKIsSeededDeriveSeed) {
  EnvConfig c = busy_config(3);
  c.max_steps = 20;
  const auto scenario = Scenario::load(c);
  constexpr uint64_t kSeed = 99;
  constexpr int kEnvs = 3;
  VecEnv vec(c, scenario, kEnvs, kSeed);
  vec.reset();
  std::vector<Env> solo;
  for (int k = 0; k < kEnvs; ++k) {
    solo.emplace_back(c, scenario);
    solo[k].reset(derive_seed(kSeed, k, 0));
    EXPECT_EQ(vec.episode_seed(k, 0), derive_seed(kSeed, k, 0));
    EXPECT_EQ(vec.env(k).metrics().seed, derive_seed(kSeed, k, 0));
  }
  std::vector<uint64_t> episode(kEnvs, 0);
  const int n = c.fleet_size;
  const size_t block = static_cast<size_t>(n) * vec.observation_size();
  std::vector<float> obs(block);
  std::vector<float> rewards(n);
  std::vector<int8_t> actions(vec.agents());
  Rng policy(5);
  int finished = 0;
  for (int s = 0; s < 70; ++s) {
    envtest::random_policy(policy, actions);
    vec.step(actions);
    for (int k = 0; k < kEnvs; ++k) {
      const StepResult r =
          solo[k].step(std::span<const int8_t>(actions).subspan(k * n, n), rewards);
      EXPECT_TRUE(same_bits(std::span<const float>(rewards), vec.rewards().subspan(k * n, n)));
      solo[k].write_observations(obs);
      if (r.done()) {
        ++finished;
        EXPECT_TRUE(vec.terminated()[k] || vec.truncated()[k]);
        EXPECT_TRUE(same_bits(std::span<const float>(obs),
                              vec.final_observations().subspan(k * block, block)));
        EXPECT_EQ(vec.finished_metrics(k).seed, derive_seed(kSeed, k, episode[k]));
        solo[k].reset(derive_seed(kSeed, k, ++episode[k]));
        EXPECT_EQ(vec.env(k).metrics().seed, derive_seed(kSeed, k, episode[k]));
        solo[k].write_observations(obs);
      }
      EXPECT_TRUE(same_bits(std::span<const float>(obs),
                            std::span<const float>(vec.observations()).subspan(k * block, block)))
          << "env " << k << " step " << s;
    }
  }
  EXPECT_GE(finished, kEnvs * 3);
}

TEST(Determinism, VecEnvResetStartsOverFromEpisodeZero) {
  EnvConfig c = busy_config(2);
  c.max_steps = 10;
  const auto scenario = Scenario::load(c);
  VecEnv used(c, scenario, 4, 7);
  used.reset();
  std::vector<int8_t> actions(used.agents(), kStay);
  for (int s = 0; s < 25; ++s) used.step(actions);  // every env is in its third episode
  used.reset();
  VecEnv fresh(c, scenario, 4, 7);
  fresh.reset();
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(used.env(k).metrics().seed, derive_seed(7, k, 0));
  }
  Rng policy(3);
  for (int s = 0; s < 30; ++s) {
    envtest::random_policy(policy, actions);
    used.step(actions);
    fresh.step(actions);
    ASSERT_TRUE(same_bits(std::span<const float>(used.observations()),
                          std::span<const float>(fresh.observations())))
        << "step " << s;
  }
}

}  // namespace
}  // namespace uavmarl
