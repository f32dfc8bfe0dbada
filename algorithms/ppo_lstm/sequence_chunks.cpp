#include "algorithms/ppo_lstm/sequence_chunks.h"

#include <stdexcept>
#include <string>

namespace uavmarl {

SequenceChunker::SequenceChunker(int agents, int fragment, int max_seq_len)
    : max_seq_len_(max_seq_len),
      chunks_(static_cast<size_t>(agents) * fragment),
      open_(agents, -1),
      next_step_(agents, 0) {}

void SequenceChunker::begin_rollout() {
  count_ = 0;
  std::fill(open_.begin(), open_.end(), -1);
  std::fill(next_step_.begin(), next_step_.end(), 0);
}

int SequenceChunker::add_step(int agent) {
  const int step = next_step_[agent]++;
  const int open = open_[agent];
  if (open >= 0 && chunks_[open].length < max_seq_len_) {
    ++chunks_[open].length;
    return -1;
  }
  if (count_ == chunks_.size()) {
    throw std::logic_error("sequence chunker: more than " + std::to_string(chunks_.size()) +
                           " steps in a rollout");
  }
  const int index = static_cast<int>(count_++);
  chunks_[index] = {agent, step, 1};
  open_[agent] = index;
  return index;
}

void chunk_mask(std::span<const SequenceChunk> chunks, std::span<const int> picked, int steps,
                std::span<uint8_t> mask) {
  const size_t batch = picked.size();
  for (int t = 0; t < steps; ++t) {
    for (size_t s = 0; s < batch; ++s) {
      mask[t * batch + s] = t < chunks[static_cast<size_t>(picked[s])].length ? 1 : 0;
    }
  }
}

}  // namespace uavmarl
