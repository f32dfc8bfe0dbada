// `uavmarl bench train`: end-to-end training throughput, sampling and learning together,
// in agent steps per second: each algorithm trains on the Brussels default at the bench's
// fleet size with the paper's overrides (steps counted per UAV action, hidden 512-256-128
// in place of RLlib's default 256-256), iterations back to back until
// bench.train_seconds pass, median of bench.repeats runs, on all threads. The ratio is to
// PPO measured in the same run (issue target: APPO and IMPALA at least 3x PPO).
#pragma once

#include <string>
#include <vector>

#include "core/bench/bench_row.h"
#include "core/config/config.h"
#include "core/registry.h"

namespace uavmarl {

struct TrainBenchOptions {
  std::vector<std::string> algorithms;  // in the order reported
  int repeats = 5;
  double seconds_per_repeat = 2.0;
  int threads = 1;
};

// BASE holds every key (run_schema); its values apply, then the paper overrides above.
std::vector<BenchRow> bench_train(const Registry& registry, const config::Config& base,
                                  const TrainBenchOptions& options);

}  // namespace uavmarl
