// Runs the cells of a sweep in-process (core/run: a heuristic cell is run_eval_job, a
// learning cell run_train_job or resume_train_job), up to --threads at once in one TBB
// arena: with at least as many cells to run as threads, each cell gets one thread;
// with fewer, each gets an equal share. Results do not depend on the split, only the
// speed does. Longer (learning) cells start first, so that they do not end the sweep
// alone. Cells' own progress lines are silenced; the sweep reports one line for all.
//
// An interrupt (the STOP flag: SIGINT, SIGTERM) starts no more cells, and each running
// cell stops at its next safe point: a learning cell checkpoints (resumable), an
// evaluating cell writes nothing (it reruns). A SIGKILL leaves finished cells' files,
// a learning cell's last checkpoint, and partial files that the next run replaces.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "core/config/schema.h"
#include "core/exec/progress.h"
#include "core/registry.h"
#include "core/sweep/cell.h"
#include "core/sweep/cell_status.h"

namespace uavmarl::sweep {

struct SweepRunOptions {
  const Registry* registry = nullptr;
  const config::Schema* schema = nullptr;  // the cells' configurations' schema
  std::string command_line;
  int threads = 1;
  bool overwrite = false;  // rerun done and resumable cells from scratch
  const std::atomic<bool>* stop = nullptr;
  ProgressReporter* progress = nullptr;  // the sweep's line; null for none
};

enum class CellEnd { kSkipped, kDone, kInterrupted, kFailed, kNotStarted };

struct CellOutcome {
  CellEnd end = CellEnd::kNotStarted;
  std::string message;  // why it failed or stopped
  double run_s = 0.0;   // the job call, as the cell measured it (set-up, files, work)
  double work_s = 0.0;  // its episodes and training alone
  int64_t resumed_at = -1;
};

struct SweepRunResult {
  std::vector<CellOutcome> outcomes;  // by position in the cells given
  double wall_s = 0.0;
  int concurrent_cells = 0;
  int threads_per_cell = 0;
  int count(CellEnd end) const;
};

// Runs CELLS (a shard's, in index order) whose STATUSES were read before: done cells are
// skipped unless options.overwrite, resumable learning cells resume.
SweepRunResult run_cells(const std::vector<const SweepCell*>& cells,
                         const std::vector<CellStatus>& statuses, const SweepRunOptions& options);

}  // namespace uavmarl::sweep
