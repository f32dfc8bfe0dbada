// `--threads N` bounds every pool: work runs inside a TBB arena of N threads
// (0 = all cores). Results never depend on N; only the speed does.
#pragma once

#include <tbb/task_arena.h>

#include <thread>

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

}  // namespace uavmarl
