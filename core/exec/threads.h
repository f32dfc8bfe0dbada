// `--threads N` bounds every pool: work runs inside a TBB arena of N threads
// (0 = all cores). Results never depend on N; only the speed does.
#pragma once

#include <tbb/task_arena.h>

#include <thread>
#include <utility>

namespace uavmarl {

inline int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

template <typename Fn>
auto run_with_threads(int requested, Fn&& fn) {
  tbb::task_arena arena(resolve_thread_count(requested));
  return arena.execute(std::forward<Fn>(fn));
}

// Where a job (core/run) runs its parallel work.
enum class JobArena {
  kOwn,     // an arena of the job's --threads, its alone
  kShared,  // the arena the caller runs in (a sweep's, shared by every cell), isolated
};

// FN in an arena of REQUESTED threads (kOwn), or in the calling thread's arena (kShared),
// isolated: while the caller waits for FN's parallel work it runs only FN's own tasks, never
// another job's (which would hold this job up until that one ended), and the arena's idle
// threads take FN's tasks, wherever they came from.
template <typename Fn>
auto run_in_arena(JobArena where, int requested, Fn&& fn) {
  if (where == JobArena::kShared) return tbb::this_task_arena::isolate(std::forward<Fn>(fn));
  return run_with_threads(requested, std::forward<Fn>(fn));
}

}  // namespace uavmarl
