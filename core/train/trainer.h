// The training loop every algorithm shares: iterations until the budget is spent (counted
// as train.count_steps_by), a learning-curve row appended and flushed after each
// (results/README.md), progress, a hook after each iteration (checkpoints), and a stop at the
// next iteration boundary on SIGINT/SIGTERM or when a loss turns non-finite.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/algorithm.h"
#include "core/exec/progress.h"
#include "core/io/location.h"
#include "core/train/episode_window.h"
#include "core/train/train_curve.h"
#include "core/train/train_keys.h"

namespace uavmarl {

// Where the loop stands: what a checkpoint stores beside the algorithm's own state.
struct TrainProgress {
  int64_t iterations = 0;
  int64_t env_steps = 0;
  int64_t agent_steps = 0;
  int64_t episodes = 0;
  double wall_s = 0.0;  // training time over every session of the run
  EpisodeWindow window;

  int64_t counted(StepCount by) const {
    return by == StepCount::kEnvSteps ? env_steps : agent_steps;
  }
  void save(h5::Location group) const;
  void load(h5::Location group);
};

struct TrainLoopOptions {
  std::string algorithm;
  int64_t budget_steps = 0;
  StepCount count_steps_by = StepCount::kEnvSteps;
  const std::atomic<bool>* stop = nullptr;
  ProgressReporter* progress = nullptr;
  // Called after every iteration's row is on disk.
  std::function<void(const TrainProgress&)> after_iteration;
};

enum class TrainLoopEnd { kBudgetSpent, kInterrupted, kNonFinite };

struct TrainLoopResult {
  TrainLoopEnd end = TrainLoopEnd::kBudgetSpent;
  std::string message;  // for kNonFinite: which scalar, its value, the iteration
};

// Continues from PROGRESS (zero for a new run), appending to CURVE.
TrainLoopResult run_training(Algorithm& algorithm, TrainCurve& curve, TrainProgress& progress,
                             const TrainLoopOptions& options);

}  // namespace uavmarl
