// `uavmarl bench env`: simulator throughput in agent-steps per second, observations
// included, on one thread and on all threads. Actions come from a table of uniform
// random actions drawn beforehand, so the figure is the simulator's, not a policy's. Then,
// per fleet size, where a single-threaded step's time goes, phase by phase
// (core/env/step_phases.h).
#pragma once

#include <vector>

#include "core/bench/bench_row.h"
#include "core/env/env_config.h"

namespace uavmarl {

struct EnvBenchOptions {
  std::vector<int> fleet_sizes = {4, 8, 16};
  std::vector<int> thread_counts = {1};  // callers add "all cores"
  int envs = 64;
  int steps_per_repeat = 4000;
  int repeats = 5;
  bool phases = true;  // also the time per step phase, one thread (rows phase_<name>)
};

std::vector<BenchRow> bench_env(const EnvConfig& base, const EnvBenchOptions& options);

}  // namespace uavmarl
