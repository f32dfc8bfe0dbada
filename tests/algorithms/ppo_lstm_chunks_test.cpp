// ppo-lstm's chunking (sequence_chunks.h) on a rollout made up by hand: 2 agents, a
// fragment of 9 steps, chunks of at most 4. Agent 0's episode ends at step 2, agent 1's
// at step 8 (the fragment's last). Expected, in the order sampling opens them:
//   chunk 0: agent 0, steps 0-2 (cut by the episode end)    chunk 1: agent 1, steps 0-3
//   chunk 2: agent 0, steps 3-6                             chunk 3: agent 1, steps 4-7
//   chunk 4: agent 0, steps 7-8                             chunk 5: agent 1, step 8
// and the next fragment opens a fresh chunk for each agent at its step 0.
#include "algorithms/ppo_lstm/sequence_chunks.h"

#include <gtest/gtest.h>

#include <vector>

namespace uavmarl {
namespace {

constexpr int kAgents = 2, kFragment = 9, kMaxLen = 4;

// Drives the chunker the way sampling does; returns, per step, the chunk opened (or -1).
std::vector<int> run_rollout(SequenceChunker& chunker) {
  const bool ends[kAgents][kFragment] = {{0, 0, 1, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0, 1}};
  std::vector<int> opened;
  chunker.begin_rollout();
  for (int t = 0; t < kFragment; ++t) {
    for (int a = 0; a < kAgents; ++a) opened.push_back(chunker.add_step(a));
    for (int a = 0; a < kAgents; ++a) {
      if (ends[a][t]) chunker.end_episode(a);
    }
  }
  return opened;
}

void expect_chunk(const SequenceChunk& c, int agent, int start, int length) {
  EXPECT_EQ(c.agent, agent);
  EXPECT_EQ(c.start, start);
  EXPECT_EQ(c.length, length);
}

TEST(SequenceChunker, CutsAtEpisodeEndsAndEveryMaxSeqLenSteps) {
  SequenceChunker chunker(kAgents, kFragment, kMaxLen);
  EXPECT_EQ(chunker.capacity(), kAgents * kFragment);
  const std::vector<int> opened = run_rollout(chunker);
  // Step-major: (t=0: a0 a1), (t=1: a0 a1), ...
  const std::vector<int> expected = {0, 1,  -1, -1, -1, -1, 2,  -1, -1,
                                     3, -1, -1, -1, -1, 4,  -1, -1, 5};
  EXPECT_EQ(opened, expected);
  const auto chunks = chunker.chunks();
  ASSERT_EQ(chunks.size(), 6u);
  expect_chunk(chunks[0], 0, 0, 3);
  expect_chunk(chunks[1], 1, 0, 4);
  expect_chunk(chunks[2], 0, 3, 4);
  expect_chunk(chunks[3], 1, 4, 4);
  expect_chunk(chunks[4], 0, 7, 2);
  expect_chunk(chunks[5], 1, 8, 1);

  // A new fragment starts every agent on a new chunk, whatever the last one held.
  run_rollout(chunker);
  ASSERT_EQ(chunker.chunks().size(), 6u);
  expect_chunk(chunker.chunks()[0], 0, 0, 3);
  expect_chunk(chunker.chunks()[1], 1, 0, 4);
}

TEST(SequenceChunker, OneChunkPerStepFitsTheCapacity) {
  SequenceChunker chunker(1, 3, kMaxLen);
  chunker.begin_rollout();
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(chunker.add_step(0), t);
    chunker.end_episode(0);  // one-step episodes: the worst case
  }
  EXPECT_EQ(chunker.chunks().size(), 3u);
  EXPECT_THROW(chunker.add_step(0), std::logic_error);
}

TEST(GatherPadded, LaysChunksOutTimeMajorWithZeroPaddingAndAMask) {
  SequenceChunker chunker(kAgents, kFragment, kMaxLen);
  run_rollout(chunker);
  // Two values per sample, agent-major: sample (a, t) holds {100 a + t, -(100 a + t)}.
  std::vector<float> source;
  for (int a = 0; a < kAgents; ++a) {
    for (int t = 0; t < kFragment; ++t) {
      source.push_back(100.0f * a + t);
      source.push_back(-(100.0f * a + t));
    }
  }
  const std::vector<int> picked = {5, 0, 2};  // (a1, step 8, 1), (a0, 0, 3), (a0, 3, 4)
  std::vector<float> out(2 * kMaxLen * picked.size(), 42.0f);
  gather_padded<float>(chunker.chunks(), picked, kFragment, kMaxLen, 2, source.data(), out.data());
  // Column t * 3 + s: step t of picked chunk s; 0 marks padding.
  const float first[kMaxLen][3] = {{108, 0, 3}, {0, 1, 4}, {0, 2, 5}, {0, 0, 6}};
  const bool real[kMaxLen][3] = {{1, 1, 1}, {0, 1, 1}, {0, 1, 1}, {0, 0, 1}};
  for (int t = 0; t < kMaxLen; ++t) {
    for (int s = 0; s < 3; ++s) {
      const size_t column = static_cast<size_t>(t) * 3 + s;
      EXPECT_EQ(out[2 * column], first[t][s]) << "t " << t << " s " << s;
      EXPECT_EQ(out[2 * column + 1], -first[t][s]) << "t " << t << " s " << s;
    }
  }
  std::vector<uint8_t> mask(kMaxLen * picked.size(), 9);
  chunk_mask(chunker.chunks(), picked, kMaxLen, mask);
  for (int t = 0; t < kMaxLen; ++t) {
    for (int s = 0; s < 3; ++s) EXPECT_EQ(mask[t * 3 + s], real[t][s]) << "t " << t << " s " << s;
  }
  // Scalars (width 1), integer actions too.
  std::vector<int> actions(kAgents * kFragment);
  for (size_t k = 0; k < actions.size(); ++k) actions[k] = static_cast<int>(k % 5) + 1;
  std::vector<int> padded(kMaxLen * picked.size(), -1);
  gather_padded<int>(chunker.chunks(), picked, kFragment, kMaxLen, 1, actions.data(),
                     padded.data());
  EXPECT_EQ(padded[0], actions[1 * kFragment + 8]);
  EXPECT_EQ(padded[1], actions[0]);
  EXPECT_EQ(padded[3], 0);  // chunk 5 has one step
  EXPECT_EQ(padded[3 * 3 + 2], actions[6]);
}

}  // namespace
}  // namespace uavmarl
