// How ppo-lstm cuts a rollout into training sequences (algorithms/README.md, `ppo-lstm`; RLlib's
// chop_into_sequences): each agent's (environment x UAV) steps, in time order, are cut
// into chunks of at most max_seq_len steps, and a chunk also ends where the agent's
// episode ends, so no chunk spans two episodes. A fragment starts a fresh chunk for every
// agent. Sampling calls add_step() for every agent at every step, before it acts, so it
// can store the recurrent state the chunk starts from; end_episode() after the step that
// ended the agent's episode.
//
// For training, gather_padded() lays B chunks out TIME-MAJOR, padded to T steps (column
// t * B + s is step t of chunk s, zero past its length), the layout nn::Lstm takes, and
// chunk_mask() marks the real steps.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace uavmarl {

struct SequenceChunk {
  int agent = 0;
  int start = 0;   // the rollout step of its first sample
  int length = 0;  // 1 .. max_seq_len
};

class SequenceChunker {
 public:
  // Room for the most chunks a rollout can have: one per sample.
  SequenceChunker(int agents, int fragment, int max_seq_len);

  void begin_rollout();
  // The next step of AGENT (its steps are numbered from 0 in the rollout): the index of
  // the chunk it starts, or -1 when it extends the agent's current chunk.
  int add_step(int agent);
  // AGENT's episode ended at the step just added: its next step starts a new chunk.
  void end_episode(int agent) { open_[agent] = -1; }

  std::span<const SequenceChunk> chunks() const { return {chunks_.data(), count_}; }
  int max_seq_len() const { return max_seq_len_; }
  int capacity() const { return static_cast<int>(chunks_.size()); }

 private:
  int max_seq_len_;
  std::vector<SequenceChunk> chunks_;  // sized once; the first count_ are this rollout's
  size_t count_ = 0;
  std::vector<int> open_;       // per agent: its current chunk, -1 when the next step opens one
  std::vector<int> next_step_;  // per agent
};

// For each of the chunks PICKED (indices into CHUNKS), copies WIDTH values per step from
// SOURCE, the rollout stored agent-major (sample of agent a at step t at a * fragment + t,
// WIDTH values each), into OUT (WIDTH x STEPS * picked.size(), column-major, time-major
// columns); columns past a chunk's length are zero (RLlib's zero padding).
template <class T>
void gather_padded(std::span<const SequenceChunk> chunks, std::span<const int> picked, int fragment,
                   int steps, int width, const T* source, T* out) {
  const auto batch = picked.size();
  for (size_t s = 0; s < batch; ++s) {
    const SequenceChunk& chunk = chunks[static_cast<size_t>(picked[s])];
    const size_t first = static_cast<size_t>(chunk.agent) * fragment + chunk.start;
    for (int t = 0; t < steps; ++t) {
      T* column = out + (static_cast<size_t>(t) * batch + s) * width;
      if (t < chunk.length) {
        std::memcpy(column, source + (first + t) * width, sizeof(T) * width);
      } else {
        std::fill(column, column + width, T{});
      }
    }
  }
}

// MASK (STEPS * picked.size(), time-major): 1 at the chunks' real steps, 0 at padding.
void chunk_mask(std::span<const SequenceChunk> chunks, std::span<const int> picked, int steps,
                std::span<uint8_t> mask);

}  // namespace uavmarl
