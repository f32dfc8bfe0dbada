#include "core/sweep/shard.h"

#include <cctype>
#include <charconv>

#include "core/error.h"

namespace uavmarl::sweep {
namespace {

bool parse_whole(std::string_view text, long& value) {
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front()))) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const std::string given = "--shard '" + std::string(text) + "'";
  const size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string_view::npos || !parse_whole(text.substr(0, slash), shard.index) ||
      !parse_whole(text.substr(slash + 1), shard.count)) {
    throw UsageError(given +
                     " is not I/N: write two whole numbers, e.g. --shard 0/4 runs the "
                     "cells whose index % 4 == 0 (Slurm: "
                     "--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  }
  if (shard.count < 1) throw UsageError(given + ": the number of shards N must be at least 1");
  if (shard.index >= shard.count) {
    throw UsageError(given + ": the shard index I must be in 0.." +
                     std::to_string(shard.count - 1) + " for N = " + std::to_string(shard.count));
  }
  return shard;
}

}  // namespace uavmarl::sweep
