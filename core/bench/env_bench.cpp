#include "core/bench/env_bench.h"

#include <tbb/task_arena.h>

#include <chrono>

#include "core/env/vec_env.h"

namespace uavmarl {
namespace {

double measure_once(VecEnv& envs, const std::vector<int8_t>& action_table, int steps,
                    size_t& cursor) {
  std::vector<int8_t> actions(envs.agents());
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    for (auto& a : actions) a = action_table[cursor++ & (action_table.size() - 1)];
    envs.step(actions);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(steps) * envs.agents() / seconds;
}

}  // namespace

std::vector<BenchRow> bench_env(const EnvConfig& base, const EnvBenchOptions& options) {
  constexpr size_t kActionTableSize = 1 << 16;  // a power of two: the cursor wraps by mask
  std::vector<int8_t> action_table(kActionTableSize);
  Rng rng(12345);
  for (auto& a : action_table) a = static_cast<int8_t>(rng.below(kActionCount));

  std::vector<BenchRow> rows;
  for (const int fleet : options.fleet_sizes) {
    EnvConfig config = base;
    config.fleet_size = fleet;
    const auto scenario = Scenario::load(config);
    double single_thread = 0.0;
    for (const int threads : options.thread_counts) {
      BenchRow row{"env", "env_step_with_obs", fleet, threads, 0, 0, 0, 0, "agent_steps/s", 0};
      tbb::task_arena arena(threads);
      arena.execute([&] {
        VecEnv envs(config, scenario, options.envs, 1);
        envs.reset();
        size_t cursor = 0;
        measure_once(envs, action_table, options.steps_per_repeat / 4, cursor);  // warm-up
        std::vector<double> samples;
        for (int r = 0; r < options.repeats; ++r) {
          samples.push_back(measure_once(envs, action_table, options.steps_per_repeat, cursor));
        }
        fill_statistics(row, samples);
      });
      if (threads == 1) single_thread = row.median;
      row.ratio = single_thread > 0 ? row.median / single_thread : 0.0;  // speed-up vs 1 thread
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace uavmarl
