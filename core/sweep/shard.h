// `--shard I/N`: this process runs only the cells whose index % N == I, so one command
// is a batch system's job array (Slurm: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT
// with --array=0-(N-1)). Shards write different files and never the same one.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace uavmarl::sweep {

struct Shard {
  long index = 0;
  long count = 1;
  bool contains(size_t cell_index) const {
    return static_cast<long>(cell_index % static_cast<size_t>(count)) == index;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "I/N" with whole numbers N >= 1 and 0 <= I < N; throws UsageError otherwise.
Shard parse_shard(std::string_view text);

}  // namespace uavmarl::sweep
