// How a learner splits a minibatch of ITEMS samples (or chunks) into PARTS contiguous parts
// computed in parallel (ppo's and ppo-lstm's minibatch_shards): part p is the p-th slice,
// the first ITEMS % PARTS of them one longer, so the parts, and so the bits of their sum,
// depend on PARTS alone.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace uavmarl {

// Part P's slice of ITEMS.
template <class T>
std::span<T> minibatch_part(std::span<T> items, size_t parts, size_t p) {
  const size_t base = items.size() / parts, extra = items.size() % parts;
  return items.subspan(p * base + std::min(p, extra), base + (p < extra ? 1 : 0));
}

// The length of part P of a minibatch of COUNT items.
inline size_t minibatch_part_size(size_t count, size_t parts, size_t p) {
  return count / parts + (p < count % parts ? 1 : 0);
}

}  // namespace uavmarl
