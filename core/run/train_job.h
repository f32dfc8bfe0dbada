// One training run as `uavmarl train` and every learning cell of `uavmarl sweep` do it:
// the live result file NAME.h5.partial (metadata, scenario, the curve row by row), a
// checkpoint file NAME.h5.ckpt every train.checkpoint_every iterations (checkpoint_file.h),
// the final checkpoint and a final evaluation of eval.episodes episodes into /eval, then
// NAME.h5 in one rename. An interrupt (SIGINT, SIGTERM) stops at the next iteration with a
// checkpoint; a non-finite loss stops with the last good checkpoint kept; resume_train_job
// continues either bit-for-bit.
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
#include "core/train/trainer.h"

namespace uavmarl {

struct TrainJob {
  const Registry* registry = nullptr;
  const config::Config* config = nullptr;  // resolved: env, run, eval, train, algorithm keys
  std::string command_line;
  std::filesystem::path out_path;  // NAME.h5
  h5::ExistingFile existing = h5::ExistingFile::kRefuse;
  // The OS threads the run may hold (TrainContext::threads); with kOwn also its arena's.
  int threads = 1;
  // kShared: a sweep's cell, whose TBB work runs in the sweep's one arena (threads.h).
  JobArena arena = JobArena::kOwn;
  const std::atomic<bool>* stop = nullptr;
  ProgressReporter* progress = nullptr;
};

enum class JobEnd { kDone, kInterrupted, kFailed };

struct TrainJobResult {
  JobEnd end = JobEnd::kDone;
  std::string message;  // why it stopped, where its files are (interrupted, failed)
  std::string algorithm;
  int fleet_size = 0;
  int64_t resumed_at_iteration = -1;  // -1: a new run
  TrainProgress progress;
  EvaluationResult eval;  // when done
};

// A new run. Refuses (UsageError) an existing NAME.h5 unless existing is kReplace, and an
// interrupted run's NAME.h5.ckpt or NAME.h5.partial unless existing is kReplace, so that
// rerunning a command never throws away work that --resume could continue.
TrainJobResult run_train_job(const TrainJob& job);

// The files of the run whose result is NAME.h5, given NAME.h5, NAME.h5.partial or
// NAME.h5.ckpt.
std::filesystem::path result_path_of(const std::filesystem::path& any_run_file);

// Continues the run whose result is job.out_path from its NAME.h5.ckpt, with the
// configuration stored there (job.config is ignored; job.threads and job.progress apply).
// Throws UsageError when the run has finished (NAME.h5 exists, unless job.existing is
// kReplace: a run started with --overwrite over a finished one replaces it at its end) or
// has no checkpoint.
TrainJobResult resume_train_job(const TrainJob& job, const config::Schema& schema);

// The iteration of NAME.h5.ckpt, or -1 when there is none or it cannot be read.
int64_t checkpoint_iteration(const std::filesystem::path& result_path);

}  // namespace uavmarl
