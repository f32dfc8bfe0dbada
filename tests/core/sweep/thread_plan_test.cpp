// How a sweep shares its threads (core/sweep/sweep_runner.h): each cell's budget of OS
// threads, the actor threads that asynchronous cells take off the shared arena (arena
// threads + actor threads never exceed --threads), and the longest-first start order.
#include <gtest/gtest.h>

#include "algorithms/register_builtin.h"
#include "core/config/ini_source.h"
#include "core/sweep/cell.h"
#include "core/sweep/sweep_runner.h"
#include "tests/core/sweep/sweep_test_schema.h"

namespace uavmarl::sweep {
namespace {

const auto kNoActors = [](size_t, int) { return 0; };

TEST(ThreadPlan, MoreCellsThanThreadsGiveOneThreadEachAndTheWholeArena) {
  const ThreadPlan plan = plan_threads(2, 7, kNoActors);
  EXPECT_EQ(plan.concurrent_cells, 2);
  EXPECT_EQ(plan.cell_threads, 1);
  EXPECT_EQ(plan.actor_threads, 0);
  EXPECT_EQ(plan.arena_threads, 2);
}

TEST(ThreadPlan, FewerCellsThanThreadsShareThemAtTheStart) {
  const ThreadPlan plan = plan_threads(8, 3, kNoActors);
  EXPECT_EQ(plan.concurrent_cells, 3);
  EXPECT_EQ(plan.cell_threads, 2);   // 8 / 3
  EXPECT_EQ(plan.arena_threads, 8);  // no actors: every thread stays in the arena
  EXPECT_EQ(plan_threads(0, 0, kNoActors).arena_threads, 1);
}

TEST(ThreadPlan, ActorThreadsComeOffTheArenaSoTheTotalStaysWithinTheThreads) {
  // Cells 0 and 2 asynchronous: with a budget of B they start B - 1 actor threads.
  const auto async_cells = [](size_t k, int budget) { return k % 2 == 0 ? budget - 1 : 0; };
  for (int threads = 1; threads <= 12; ++threads) {
    for (int cells = 1; cells <= 5; ++cells) {
      const ThreadPlan plan = plan_threads(threads, cells, async_cells);
      EXPECT_LE(plan.arena_threads + plan.actor_threads, std::max(1, threads));
      EXPECT_GE(plan.arena_threads, plan.concurrent_cells) << threads << " " << cells;
      EXPECT_LE(plan.concurrent_cells * plan.cell_threads, std::max(1, threads));
    }
  }
  const ThreadPlan plan = plan_threads(8, 3, async_cells);
  EXPECT_EQ(plan.cell_threads, 2);
  EXPECT_EQ(plan.actor_threads, 2);  // cells 0 and 2, one each
  EXPECT_EQ(plan.arena_threads, 6);
  // An algorithm that claims more than its budget allows is held to budget - 1.
  EXPECT_EQ(plan_threads(4, 1, [](size_t, int) { return 99; }).arena_threads, 1);
  EXPECT_EQ(plan_threads(2, 7, async_cells).actor_threads, 0);  // budget 1: lock-step
}

TEST(ThreadPlan, ImpalaAndAppoTakeActorThreadsOnlyWhenAsynchronous) {
  Registry registry;
  register_builtin_algorithms(registry);
  config::Schema schema = testing::sweep_schema();
  config::Config config(schema);
  config.set("train.workers", "3", "test");
  for (const char* name : {"impala", "appo"}) {
    const AlgorithmEntry& entry = registry.algorithm(name);
    ASSERT_TRUE(entry.extra_threads) << name;
    EXPECT_EQ(entry.extra_threads(config, 1), 0) << name;
    EXPECT_EQ(entry.extra_threads(config, 2), 1) << name;
    EXPECT_EQ(entry.extra_threads(config, 8), 3) << name;  // one per actor at most
  }
  config.set("train.deterministic", "true", "test");
  EXPECT_EQ(registry.algorithm("impala").extra_threads(config, 8), 0);
  for (const char* name : {"ppo", "ppo-large", "ppo-lstm", "a2c", "mappo"})
    EXPECT_FALSE(registry.algorithm(name).extra_threads) << name;
}

TEST(StartOrder, LearningCellsFirstLongestFirstTiesInIndexOrder) {
  Registry registry;
  register_builtin_algorithms(registry);
  registry.add_policy({.name = "greedy", .description = "greedy"});
  config::Config base(testing::sweep_schema());
  const auto cell = [&](const std::string& algo, CellKind kind, int fleet, const char* steps) {
    SweepCell c(base);
    c.algorithm = algo;
    c.kind = kind;
    c.fleet_size = fleet;
    c.config.set("train.env_steps", steps, "test");
    return c;
  };
  const std::vector<SweepCell> all = {
      cell("greedy", CellKind::kHeuristic, 4, "1000"),    // 0
      cell("ppo", CellKind::kLearning, 4, "1000"),        // 1
      cell("ppo-lstm", CellKind::kLearning, 4, "1000"),   // 2: 1.9 x ppo's cost
      cell("mappo", CellKind::kLearning, 4, "1000"),      // 3: ties with 1
      cell("ppo", CellKind::kLearning, 8, "1000"),        // 4: twice the agent steps: 2.0
      cell("impala", CellKind::kLearning, 4, "1000"),     // 5
      cell("ppo-large", CellKind::kLearning, 4, "1000"),  // 6: done, skipped
  };
  std::vector<const SweepCell*> cells;
  for (const SweepCell& c : all) cells.push_back(&c);
  std::vector<CellStatus> statuses(all.size());
  statuses[6].state = CellState::kDone;
  EXPECT_EQ(start_order(cells, statuses, false, registry), (std::vector<size_t>{4, 2, 1, 3, 5, 0}));
  EXPECT_EQ(start_order(cells, statuses, true, registry),
            (std::vector<size_t>{4, 2, 6, 1, 3, 5, 0}));  // ppo-large: 1.1
  EXPECT_EQ(estimated_cost(*cells[0], registry), 0.0);
  EXPECT_DOUBLE_EQ(estimated_cost(*cells[1], registry), 4000.0);  // env steps x fleet
}

}  // namespace
}  // namespace uavmarl::sweep
