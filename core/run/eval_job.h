// One evaluation as `uavmarl eval` and every heuristic cell of `uavmarl sweep` do it: E
// episodes of a policy (a registered heuristic, or the policy trained into a checkpoint
// file) written atomically to one HDF5 file: metadata, /scenario and /eval. Interrupted,
// it writes nothing.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include "core/config/config.h"
#include "core/eval/evaluator.h"
#include "core/exec/progress.h"
#include "core/exec/threads.h"
#include "core/io/atomic_file.h"
#include "core/registry.h"
#include "core/run/train_job.h"

namespace uavmarl {

struct EvalJob {
  const Registry* registry = nullptr;
  const config::Config* config = nullptr;  // resolved: env, run and eval keys (and more)
  std::string command_line;
  std::string checkpoint;  // a training result file; empty: the heuristic eval.policy
  // Empty: config::output_path for the policy's name.
  std::filesystem::path out_path;
  h5::ExistingFile existing = h5::ExistingFile::kRefuse;
  int threads = 1;  // with kOwn, its arena's; recorded in the result file either way
  // kShared: a sweep's cell, whose episodes run in the sweep's one arena (threads.h).
  JobArena arena = JobArena::kOwn;
  const std::atomic<bool>* stop = nullptr;
  ProgressReporter* progress = nullptr;
};

struct EvalJobResult {
  JobEnd end = JobEnd::kDone;
  std::string policy;
  std::filesystem::path out_path;
  int fleet_size = 0;
  std::string scenario_origin;  // Scenario::origin()
  EvaluationResult eval;
};

// Throws UsageError for an unknown policy, a bad checkpoint or a refused output file, all
// before any episode runs.
EvalJobResult run_eval_job(const EvalJob& job);

// The evaluation eval.* and run.seed describe, stopping on STOP and reporting "eval
// POLICY: done/total episodes" to PROGRESS (when not null): what an eval run and a training
// run's final evaluation both play.
EvaluationOptions evaluation_options(const config::Config& config, const std::string& policy,
                                     const std::atomic<bool>* stop, ProgressReporter* progress);

}  // namespace uavmarl
