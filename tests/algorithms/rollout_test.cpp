// The synchronous samplers' rollout (algorithms/common/rollout.h): agent-major samples,
// the next state's value as each step's bootstrap within an episode, the critic's value of
// the final observation where an episode times out (not 0: truncation bootstraps), the
// current observation's value at the fragment's cut, and the steps counted. With a
// centralised critic it stores the VecEnv's centralised inputs, and a value normaliser
// de-normalises every value and bootstrap.
#include "algorithms/common/rollout.h"

#include <gtest/gtest.h>

#include "algorithms/common/actor_critic.h"
#include "algorithms/common/value_normalizer.h"

namespace uavmarl {
namespace {

constexpr int kFleet = 2, kEnvs = 3, kMaxSteps = 10, kFragment = 25;

EnvConfig short_episodes() {
  EnvConfig c;
  c.fleet_size = kFleet;
  c.max_steps = kMaxSteps;  // every episode times out within the fragment
  return c;
}

TEST(Rollout, BootstrapsWithinEpisodesOnTimeOutAndAtTheCut) {
  const EnvConfig c = short_episodes();
  VecEnv envs(c, Scenario::load(c), kEnvs, 7);
  envs.reset();
  ActorCritic net(envs.observation_size(), {8}, 3);
  Rollout rollout(envs.agents(), kFragment, envs.observation_size());
  Rng rng(4);
  IterationStats stats;
  rollout.collect(envs, net, rng, stats);

  EXPECT_EQ(stats.env_steps, kFragment * kEnvs);
  EXPECT_EQ(stats.agent_steps, kFragment * kEnvs * kFleet);
  EXPECT_EQ(stats.episodes.size(), static_cast<size_t>(2 * kEnvs));  // at steps 10 and 20
  for (int a = 0; a < envs.agents(); ++a) {
    for (int t = 0; t < kFragment; ++t) {
      const size_t k = rollout.index(a, t);
      const bool timed_out = (t + 1) % kMaxSteps == 0;
      ASSERT_EQ(rollout.episode_end()[k], timed_out) << "agent " << a << " step " << t;
      if (t + 1 < kFragment && !timed_out) {
        EXPECT_EQ(rollout.next_values()[k], rollout.values()[k + 1]);  // V(s_{t+1})
      }
      if (timed_out) {  // V(final observation): neither 0 nor the next episode's first value
        EXPECT_NE(rollout.next_values()[k], 0.0f);
        EXPECT_NE(rollout.next_values()[k], rollout.values()[k + 1]);
      }
    }
  }
  // The cut: the value of the observation the environments are in now.
  const nn::ConstMatrixMap<float> now(envs.observations().data(), envs.observation_size(),
                                      envs.agents());
  const nn::Matrix<float> values_now = net.forward_values(now);
  for (int a = 0; a < envs.agents(); ++a) {
    EXPECT_EQ(rollout.next_values()[rollout.index(a, kFragment - 1)], values_now(0, a));
  }
}

TEST(Rollout, ObservationsFormOneColumnPerSample) {
  const EnvConfig c = short_episodes();
  VecEnv envs(c, Scenario::load(c), kEnvs, 8);
  envs.reset();
  ActorCritic net(envs.observation_size(), {8}, 3);
  Rollout rollout(envs.agents(), kFragment, envs.observation_size());
  const std::vector<float> first(envs.observations().begin(), envs.observations().end());
  Rng rng(5);
  IterationStats stats;
  rollout.collect(envs, net, rng, stats);
  const auto obs = rollout.observations();
  for (int a = 0; a < envs.agents(); ++a) {  // step 0 of agent a: its reset observation
    for (int i = 0; i < envs.observation_size(); ++i) {
      EXPECT_EQ(obs(i, static_cast<nn::Index>(rollout.index(a, 0))),
                first[static_cast<size_t>(a) * envs.observation_size() + i]);
    }
  }
}

TEST(Rollout, CentralisedInputsAndDenormalisedValues) {
  const EnvConfig c = short_episodes();
  ValueNormalizer norm;
  norm.update(std::vector<float>{-40.0f, 10.0f, 90.0f});  // mean 20, std ~53
  VecEnv envs_a(c, Scenario::load(c), kEnvs, 9), envs_b(c, Scenario::load(c), kEnvs, 9);
  for (VecEnv* envs : {&envs_a, &envs_b}) {
    envs->enable_centralised_inputs();
    envs->reset();
  }
  const int size = envs_a.centralised_input_size();
  const std::vector<float> first(envs_a.centralised_inputs().begin(),
                                 envs_a.centralised_inputs().end());
  ActorCritic net(envs_a.observation_size(), {8}, 3, nn::Precision::kF32, size);
  Rollout plain(envs_a.agents(), kFragment, size, true);
  Rollout normalised(envs_b.agents(), kFragment, size, true);
  Rng rng_a(6), rng_b(6);
  IterationStats stats;
  plain.collect(envs_a, net, rng_a, stats);
  normalised.collect(envs_b, net, rng_b, stats, &norm);
  for (int a = 0; a < envs_a.agents(); ++a) {  // step 0: the reset's centralised input
    const auto column = plain.observation(plain.index(a, 0));
    for (int i = 0; i < size; ++i) EXPECT_EQ(column[i], first[static_cast<size_t>(a) * size + i]);
  }
  for (size_t k = 0; k < static_cast<size_t>(plain.samples()); ++k) {
    ASSERT_EQ(normalised.actions()[k], plain.actions()[k]);  // the same play
    EXPECT_EQ(normalised.values()[k], norm.denormalize(plain.values()[k]));
    EXPECT_EQ(normalised.next_values()[k],
              norm.denormalize(plain.next_values()[k]));  // time-outs only: no zeros
  }
}

}  // namespace
}  // namespace uavmarl
