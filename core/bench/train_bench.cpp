#include "core/bench/train_bench.h"

#include <chrono>

#include "core/algorithm.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/exec/threads.h"

namespace uavmarl {
namespace {

// The paper's configuration, as far as it changes speed: as experiments/paper/paper.ini,
// its 512-256-128 MLP replaces RLlib's default fcnet (256-256) wherever a hidden key has
// that default (ppo-lstm's trunk is ppo.hidden; ppo-large keeps its own 512-512-256).
config::Config paper_config(const config::Config& base, const std::string& algorithm) {
  config::Config c = base;
  const std::string_view origin = "bench train";
  c.set("train.algo", algorithm, origin);
  c.set("train.count_steps_by", "agent_steps", origin);
  for (const auto& key : c.schema().keys()) {
    if (key.name.ends_with(".hidden") && c.is_default(key.name) &&
        c.get_text(key.name) == "256,256") {
      c.set(key.name, "512,256,128", origin);
    }
  }
  return c;
}

double measure(Algorithm& algorithm, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int64_t agent_steps = 0;
  double elapsed = 0;
  do {
    agent_steps += algorithm.train_iteration().agent_steps;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return agent_steps / elapsed;
}

}  // namespace

std::vector<BenchRow> bench_train(const Registry& registry, const config::Config& base,
                                  const TrainBenchOptions& options) {
  std::vector<BenchRow> rows;
  double ppo_rate = 0;
  for (const std::string& name : options.algorithms) {
    const AlgorithmEntry& entry = registry.algorithm(name);
    const config::Config config = paper_config(base, entry.name);
    const EnvConfig env = env_config_from(config);
    const auto scenario = Scenario::load(env);
    const auto seed = static_cast<uint64_t>(config::run_settings_from(config).seed);
    BenchRow row;
    row.suite = "train";
    row.name = entry.name;
    row.fleet_size = env.fleet_size;
    row.threads = options.threads;
    row.repeats = options.repeats;
    row.unit = "agent_steps/s";
    std::vector<double> samples;
    run_with_threads(options.threads, [&] {
      auto algorithm = entry.make(TrainContext{config, env, scenario, seed});
      algorithm->train_iteration();  // warm-up: first-touch of every buffer
      for (int r = 0; r < options.repeats; ++r) {
        samples.push_back(measure(*algorithm, options.seconds_per_repeat));
      }
      return 0;
    });
    fill_statistics(row, samples);
    if (entry.name == "ppo") ppo_rate = row.median;
    rows.push_back(row);
  }
  for (BenchRow& row : rows) row.ratio = ppo_rate > 0 ? row.median / ppo_rate : 0.0;
  return rows;
}

}  // namespace uavmarl
