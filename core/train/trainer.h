// The training loop every algorithm shares: iterations until the budget is spent (counted
// as train.count_steps_by), a learning-curve row appended and flushed to /train/curve after
// each (results.md), progress, and a stop at the next iteration boundary on SIGINT/SIGTERM.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "core/algorithm.h"
#include "core/exec/progress.h"
#include "core/io/file.h"
#include "core/train/train_keys.h"

namespace uavmarl {

struct TrainLoopOptions {
  std::string algorithm;
  int64_t budget_steps = 0;
  StepCount count_steps_by = StepCount::kEnvSteps;
  const std::atomic<bool>* stop = nullptr;
  ProgressReporter* progress = nullptr;
};

struct TrainLoopResult {
  int64_t iterations = 0;
  int64_t env_steps = 0;
  int64_t agent_steps = 0;
  double wall_s = 0.0;
  double last_return_mean = 0.0;
  double last_success_rate = 0.0;
  bool interrupted = false;
};

// Appends to FILE's /train/curve, which it creates.
TrainLoopResult run_training(Algorithm& algorithm, h5::File& file, const TrainLoopOptions& options);

// Writes /train/checkpoint: the algorithm's state plus the loop's counters.
void write_checkpoint(h5::File& file, const Algorithm& algorithm, const TrainLoopResult& counters);

}  // namespace uavmarl
