// Runs the cells of a sweep in-process (core/run: a heuristic cell is run_eval_job, a
// learning cell run_train_job or resume_train_job), up to --threads at once, in one TBB
// arena shared by every cell (nested parallelism): each running cell holds one of its
// threads, and the threads no cell holds (a cell ended and none is left to start) take
// the running cells' parallel work (TBB work stealing), so a long last cell's parallel work
// (environment steps, minibatch shards, evaluation episodes) no longer waits for one thread
// while the other cores idle; its serial parts still run on one. Each cell runs isolated
// (threads.h, JobArena::kShared): while it waits for its own parallel work it never picks up
// another cell's. Results do not depend on the sharing, only the speed does: an algorithm's run is
// a pure function of its configuration and seed, whatever its thread count.
//
// The asynchronous actors of IMPALA and APPO (train.deterministic = false) stay OS threads,
// not arena tasks: an actor's loop blocks on the full queue for as long as the cell runs,
// and two such cells whose learners held the arena's two threads, each waiting for
// fragments from actor tasks that no thread was free to run, would deadlock. So each cell gets a
// budget of OS threads (TrainContext:: threads), its fair share fixed at the start: threads /
// min(threads, cells), at least 1; a cell that starts actor threads with it
// (AlgorithmEntry::extra_threads) takes them off the arena, which gets the rest (ThreadPlan). The
// cell's thread and its actors then never exceed its budget, and arena threads plus actor threads
// never exceed --threads. With at least as many cells as threads the budget is 1: asynchronous
// cells run their actors in lock-step (ActorPool), on the shared arena, as they did before the
// arena was shared.
//
// Cells start longest first (LPT scheduling, a classic bound on the makespan): learning
// cells before evaluations, learning cells by their estimated cost (the algorithm's
// AlgorithmEntry::relative_cost x its budget in agent steps), ties in index order. The
// order is a function of the cells alone, and no result depends on it. Cells' own progress
// lines are silenced; the sweep reports one line for all.
//
// An interrupt (the STOP flag: SIGINT, SIGTERM) starts no more cells, and each running
// cell stops at its next safe point: a learning cell checkpoints (resumable), an
// evaluating cell writes nothing (it reruns). A SIGKILL leaves finished cells' files,
// a learning cell's last checkpoint, and partial files that the next run replaces.
#pragma once

#include <atomic>
#include <functional>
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

// How a sweep of THREADS threads shares them between the cells it runs (the header's
// comment says why).
struct ThreadPlan {
  int concurrent_cells = 0;  // cells running at once: min(threads, cells), at least 1
  int cell_threads = 0;      // each cell's budget of OS threads: threads / concurrent_cells
  int actor_threads = 0;     // the most OS threads that concurrent cells start beyond their own
  int arena_threads = 0;     // the shared arena's: threads - actor_threads
};

// The plan for CELLS cells, EXTRA_THREADS(k, budget) being the OS threads cell k starts
// beyond its own with that budget (clamped to budget - 1).
ThreadPlan plan_threads(int threads, int cells,
                        const std::function<int(size_t cell, int budget)>& extra_threads);

// A learning cell's estimated run time, in ppo agent steps (AlgorithmEntry::relative_cost
// x the training budget in agent steps); 0 for an evaluation. Orders the cells only.
double estimated_cost(const SweepCell& cell, const Registry& registry);

// The positions of CELLS to run (not done, unless OVERWRITE), in their start order:
// learning cells first, then by estimated_cost, longest first, ties in position order.
std::vector<size_t> start_order(const std::vector<const SweepCell*>& cells,
                                const std::vector<CellStatus>& statuses, bool overwrite,
                                const Registry& registry);

struct SweepRunResult {
  std::vector<CellOutcome> outcomes;  // by position in the cells given
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the process's CPU time (user + system) while the cells ran
  ThreadPlan plan;
  std::vector<size_t> order;  // the positions run, in their start order
  int count(CellEnd end) const;
};

// Runs CELLS (a shard's, in index order) whose STATUSES were read before: done cells are
// skipped unless options.overwrite, resumable learning cells resume.
SweepRunResult run_cells(const std::vector<const SweepCell*>& cells,
                         const std::vector<CellStatus>& statuses, const SweepRunOptions& options);

}  // namespace uavmarl::sweep
