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

// Where one thread's steps go: each phase's median time per environment step over the
// repeats (bench rows "phase_<name>", ratio: the phase's share of the step). The clock
// reads add to every phase, so the sum exceeds the untimed step; the shares still say
// where the time goes.
void add_phase_rows(const EnvConfig& config, const std::shared_ptr<const Scenario>& scenario,
                    const EnvBenchOptions& options, const std::vector<int8_t>& action_table,
                    std::vector<BenchRow>& rows) {
  VecEnv envs(config, scenario, options.envs, 1);
  envs.reset();
  StepPhaseTimer timer;
  envs.set_phase_timer(&timer);
  size_t cursor = 0;
  std::vector<std::vector<double>> per_phase(kStepPhaseCount);
  tbb::task_arena one(1);
  one.execute([&] {
    for (int r = 0; r < options.repeats; ++r) {
      timer.clear();
      measure_once(envs, action_table, options.steps_per_repeat, cursor);
      const double env_steps = static_cast<double>(options.steps_per_repeat) * options.envs;
      for (int p = 0; p < kStepPhaseCount; ++p) {
        per_phase[p].push_back(timer.seconds(static_cast<StepPhase>(p)) / env_steps * 1e9);
      }
    }
  });
  envs.set_phase_timer(nullptr);
  const size_t first = rows.size();
  double total = 0.0;
  for (int p = 0; p < kStepPhaseCount; ++p) {
    BenchRow row{"env",
                 std::string("phase_") + step_phase_name(static_cast<StepPhase>(p)),
                 config.fleet_size,
                 1,
                 0,
                 0,
                 0,
                 0,
                 "ns/env_step",
                 0};
    fill_statistics(row, per_phase[p]);
    total += row.median;
    rows.push_back(row);
  }
  for (size_t i = first; i < rows.size(); ++i)
    rows[i].ratio = total > 0 ? rows[i].median / total : 0;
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
    if (options.phases) add_phase_rows(config, scenario, options, action_table, rows);
  }
  return rows;
}

}  // namespace uavmarl
