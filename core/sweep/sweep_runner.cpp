#include "core/sweep/sweep_runner.h"

#include <sys/resource.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <numeric>
#include <thread>

#include "core/run/eval_job.h"
#include "core/run/train_job.h"
#include "core/train/train_keys.h"

namespace uavmarl::sweep {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The process's CPU time so far, every thread's, user and system.
double process_cpu_s() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

CellEnd end_of(JobEnd end) {
  switch (end) {
    case JobEnd::kDone:
      return CellEnd::kDone;
    case JobEnd::kInterrupted:
      return CellEnd::kInterrupted;
    case JobEnd::kFailed:
      return CellEnd::kFailed;
  }
  return CellEnd::kFailed;
}

CellOutcome run_heuristic(const SweepCell& cell, int threads, const SweepRunOptions& options) {
  EvalJob job;
  job.registry = options.registry;
  job.config = &cell.config;
  job.command_line = options.command_line;
  job.out_path = cell.path;
  // Only a cell that is not done runs, or one that --overwrite redoes.
  job.existing = h5::ExistingFile::kReplace;
  job.threads = threads;
  job.arena = JobArena::kShared;
  job.stop = options.stop;
  const EvalJobResult result = run_eval_job(job);
  CellOutcome outcome;
  outcome.end = end_of(result.end);
  outcome.work_s = result.eval.wall_s;
  if (result.end == JobEnd::kInterrupted) outcome.message = "interrupted; it reruns next time";
  return outcome;
}

CellOutcome run_learning(const SweepCell& cell, const CellStatus& status, int threads,
                         const SweepRunOptions& options) {
  TrainJob job;
  job.registry = options.registry;
  job.config = &cell.config;
  job.command_line = options.command_line;
  job.out_path = cell.path;
  // A todo cell may have a stale partial or unreadable checkpoint: start it afresh.
  job.existing = h5::ExistingFile::kReplace;
  job.threads = threads;
  job.arena = JobArena::kShared;
  job.stop = options.stop;
  const bool resume = status.state == CellState::kResumable && !options.overwrite;
  const TrainJobResult result =
      resume ? resume_train_job(job, *options.schema) : run_train_job(job);
  CellOutcome outcome;
  outcome.end = end_of(result.end);
  outcome.message = result.message;
  outcome.work_s = result.progress.wall_s + result.eval.wall_s;
  outcome.resumed_at = result.resumed_at_iteration;
  return outcome;
}

CellOutcome run_cell(const SweepCell& cell, const CellStatus& status, int threads,
                     const SweepRunOptions& options) {
  const auto start = Clock::now();
  CellOutcome outcome;
  try {
    // Isolated as a whole, not only in its jobs' parallel parts: a thread waiting in the
    // set-up (building the algorithm, the files) must not start another cell either.
    outcome = tbb::this_task_arena::isolate([&] {
      return cell.kind == CellKind::kHeuristic ? run_heuristic(cell, threads, options)
                                               : run_learning(cell, status, threads, options);
    });
  } catch (const std::exception& error) {
    // One cell's failure (a bad scenario file, a full disk) does not stop the others.
    outcome.end = CellEnd::kFailed;
    outcome.message = error.what();
  }
  outcome.run_s = seconds_since(start);
  return outcome;
}

// The sweep's one progress line, refreshed by a ticker thread and as cells end.
class SweepProgress {
 public:
  SweepProgress(ProgressReporter* reporter, int total, int skipped, int to_run)
      : reporter_(reporter), total_(total), skipped_(skipped), to_run_(to_run) {
    if (reporter_) ticker_ = std::thread([this] { tick(); });
  }
  ~SweepProgress() { stop(); }

  void started() { ++running_; }
  void ended(CellEnd end) {
    --running_;
    ++ended_;
    if (end == CellEnd::kFailed) ++failed_;
    if (end == CellEnd::kDone) ++done_;
    report(false);
  }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
    report(true);
    if (reporter_) reporter_->finish();
  }

 private:
  void tick() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; })) {
      lock.unlock();
      report(false);
      lock.lock();
    }
  }

  void report(bool force) {
    if (!reporter_) return;
    const double elapsed = seconds_since(start_);
    const int ended = ended_.load();
    const double eta = ended > 0 ? (to_run_ - ended) * elapsed / ended : -1.0;
    std::string line = "sweep: " + std::to_string(skipped_ + done_.load()) + "/" +
                       std::to_string(total_) + " cells done";
    if (skipped_ > 0) line += " (" + std::to_string(skipped_) + " skipped)";
    line += ", " + std::to_string(running_.load()) + " running";
    if (failed_.load() > 0) line += ", " + std::to_string(failed_.load()) + " failed";
    line += ", " + ProgressReporter::format_duration(elapsed) + " elapsed, ETA " +
            ProgressReporter::format_duration(eta);
    reporter_->report(line, force);
  }

  ProgressReporter* reporter_;
  const int total_, skipped_, to_run_;
  std::atomic<int> running_{0}, ended_{0}, done_{0}, failed_{0};
  const Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread ticker_;
};

}  // namespace

ThreadPlan plan_threads(int threads, int cells,
                        const std::function<int(size_t cell, int budget)>& extra_threads) {
  ThreadPlan plan;
  threads = std::max(1, threads);
  plan.concurrent_cells = std::max(1, std::min(threads, cells));
  plan.cell_threads = std::max(1, threads / plan.concurrent_cells);
  std::vector<int> extra;
  for (int k = 0; k < cells; ++k) {
    extra.push_back(std::clamp(extra_threads(static_cast<size_t>(k), plan.cell_threads), 0,
                               plan.cell_threads - 1));
  }
  // Whichever cells run together, at most concurrent_cells of them: the largest extras.
  // (With more cells than threads the budget is 1 and every extra is 0.)
  const auto running = extra.begin() + std::min<int>(plan.concurrent_cells, cells);
  std::partial_sort(extra.begin(), running, extra.end(), std::greater<>());
  plan.actor_threads = std::accumulate(extra.begin(), running, 0);
  // Each cell's thread and actors fit its budget, and the budgets fit THREADS, so the arena
  // keeps at least one thread per running cell.
  plan.arena_threads = threads - plan.actor_threads;
  return plan;
}

double estimated_cost(const SweepCell& cell, const Registry& registry) {
  if (cell.kind != CellKind::kLearning) return 0.0;
  // Planning must not end the sweep: a cell whose settings do not read fails later, in
  // run_cell, as that cell alone, and here only loses its place in the order.
  TrainSettings train;
  try {
    train = train_settings_from(cell.config);
  } catch (const std::exception&) {
    return 0.0;
  }
  const double agent_steps = train.count_steps_by == StepCount::kAgentSteps
                                 ? static_cast<double>(train.budget_steps)
                                 : static_cast<double>(train.budget_steps) * cell.fleet_size;
  return registry.has_algorithm(cell.algorithm)
             ? registry.algorithm(cell.algorithm).relative_cost * agent_steps
             : 0.0;
}

std::vector<size_t> start_order(const std::vector<const SweepCell*>& cells,
                                const std::vector<CellStatus>& statuses, bool overwrite,
                                const Registry& registry) {
  std::vector<size_t> order;
  std::vector<double> cost(cells.size(), 0.0);
  for (size_t i = 0; i < cells.size(); ++i) {
    if (statuses[i].state == CellState::kDone && !overwrite) continue;
    order.push_back(i);
    cost[i] = estimated_cost(*cells[i], registry);
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const bool a_learns = cells[a]->kind == CellKind::kLearning;
    const bool b_learns = cells[b]->kind == CellKind::kLearning;
    if (a_learns != b_learns) return a_learns;
    return cost[a] > cost[b];
  });
  return order;
}

int SweepRunResult::count(CellEnd end) const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(),
                                        [&](const CellOutcome& o) { return o.end == end; }));
}

SweepRunResult run_cells(const std::vector<const SweepCell*>& cells,
                         const std::vector<CellStatus>& statuses, const SweepRunOptions& options) {
  const auto start = Clock::now();
  const double cpu_start = process_cpu_s();
  SweepRunResult result;
  result.outcomes.resize(cells.size());
  result.order = start_order(cells, statuses, options.overwrite, *options.registry);
  const std::vector<size_t>& order = result.order;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (statuses[i].state == CellState::kDone && !options.overwrite) {
      result.outcomes[i].end = CellEnd::kSkipped;
    }
  }
  result.plan =
      plan_threads(options.threads, static_cast<int>(order.size()), [&](size_t k, int budget) {
        const SweepCell& cell = *cells[order[k]];
        if (cell.kind != CellKind::kLearning) return 0;
        try {  // as estimated_cost: a cell that cannot say fails in run_cell, alone
          const AlgorithmEntry& entry = options.registry->algorithm(cell.algorithm);
          return entry.extra_threads ? entry.extra_threads(cell.config, budget) : 0;
        } catch (const std::exception&) {
          return 0;
        }
      });
  const ThreadPlan& plan = result.plan;

  SweepProgress progress(options.progress, static_cast<int>(cells.size()),
                         static_cast<int>(cells.size() - order.size()),
                         static_cast<int>(order.size()));
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    while (!(options.stop && options.stop->load())) {
      const size_t k = next.fetch_add(1);
      if (k >= order.size()) return;  // this thread now helps the cells still running
      const size_t i = order[k];
      progress.started();
      result.outcomes[i] = run_cell(*cells[i], statuses[i], plan.cell_threads, options);
      progress.ended(result.outcomes[i].end);
    }
  };
  if (!order.empty()) {
    tbb::task_arena arena(plan.arena_threads);
    arena.execute([&] {
      tbb::task_group group;
      for (int w = 0; w < plan.concurrent_cells; ++w) group.run(worker);
      group.wait();
    });
  }
  progress.stop();
  result.wall_s = seconds_since(start);
  result.cpu_s = process_cpu_s() - cpu_start;
  return result;
}

}  // namespace uavmarl::sweep
