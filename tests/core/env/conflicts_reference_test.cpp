// core/env/RULES.md section 2 (conflicts): after the moves of every step each cell holding
// two or more UAVs adds one. The per-cell stamps of env_moves.cpp must equal a plain count
// over random play, step by step, for fleets small and large.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "core/env/env.h"
#include "core/random/rng.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

int crowded_cells(const Env& env) {
  std::map<std::pair<int, int>, int> count;
  for (const Uav& uav : env.uavs()) ++count[{uav.cell.x, uav.cell.y}];
  int crowded = 0;
  for (const auto& [cell, uavs] : count) crowded += uavs >= 2 ? 1 : 0;
  return crowded;
}

TEST(ConflictsReference, EveryStepAddsTheCellsHoldingTwoOrMoreUavs) {
  for (int n : {1, 2, 3, 8, 16, 32, 33, 48}) {
    EnvConfig c;  // Brussels: every UAV starts on one of two depots
    c.fleet_size = n;
    Env env(c, Scenario::load(c));
    std::vector<int8_t> actions(n);
    std::vector<float> rewards(n);
    Rng policy(n);
    int steps = 0;
    for (int e = 0; e < 3; ++e) {
      env.reset(e);
      while (!env.done()) {
        // Mostly staying, so UAVs stay crowded near the depots.
        for (auto& a : actions) {
          a = policy.uniform() < 0.6 ? int8_t{kStay}
                                     : static_cast<int8_t>(policy.below(kActionCount));
        }
        const int before = env.metrics().conflicts;
        env.step(actions, rewards);
        ASSERT_EQ(env.metrics().conflicts - before, crowded_cells(env))
            << "N = " << n << ", episode " << e << ", step " << env.step_count();
        ++steps;
      }
    }
    EXPECT_GT(steps, 3);
  }
}

}  // namespace
}  // namespace uavmarl
