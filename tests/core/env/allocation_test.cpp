// core/env/RULES.md section 7 ("Build it without heap allocation per step"), and env.h's
// promise that reset() and step() never allocate: a counting replacement of the global
// operator new (tests/support/allocation_counter.h), active only on this thread while the
// measured loop runs.
#include <gtest/gtest.h>

#include <vector>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"
#include "tests/support/allocation_counter.h"

namespace uavmarl {
namespace {

TEST(Allocation, ResetStepAndObservationsDoNotAllocate) {
  for (int fleet : {1, 8, 16}) {
    for (int pending : {1, 3}) {
      EnvConfig c;  // Brussels
      c.fleet_size = fleet;
      c.obs_pending_tasks = pending;
      c.arrival_rate = 0.3;
      c.consumption = 0.2;  // restocks
      c.comm_relay = fleet == 8;
      Env env(c, Scenario::load(c));
      std::vector<float> obs(static_cast<size_t>(fleet) * env.observation_size());
      std::vector<float> one(env.observation_size());
      std::vector<int8_t> actions(fleet);
      std::vector<float> rewards(fleet);
      Rng policy(4);
      int steps = 0;
      long allocations = 0;
      {
        test::AllocationCounter counter;
        for (uint64_t seed = 0; seed < 6; ++seed) {
          env.reset(seed);
          while (!env.done()) {
            if (seed % 2 == 0) {
              envtest::random_policy(policy, actions);
            } else {
              envtest::seek_policy(env, actions);
            }
            env.step(actions, rewards);
            env.write_observations(obs);
            env.write_observation(fleet - 1, one.data());
            ++steps;
          }
        }
        allocations = counter.count();
      }
      EXPECT_GT(steps, 100);
      EXPECT_EQ(allocations, 0) << "N = " << fleet << ", obs.pending_tasks = " << pending;
    }
  }
}

TEST(Allocation, TheCounterSeesTheSimulatorsAllocations) {
  // The task log is the one documented allocation: recording must be counted.
  EnvConfig c;
  c.fleet_size = 2;
  c.arrival_rate = 1.0;
  Env env(c, Scenario::load(c));
  env.set_record_tasks(true);
  std::vector<int8_t> actions(2, kStay);
  std::vector<float> rewards(2);
  long allocations = 0;
  {
    test::AllocationCounter counter;
    env.reset(1);
    for (int t = 0; t < 50; ++t) env.step(actions, rewards);
    allocations = counter.count();
  }
  EXPECT_GT(allocations, 0);
}

}  // namespace
}  // namespace uavmarl
