// How every episode of uavmarl is seeded: the one rule (core/env/RULES.md section 8).
//
// An episode belongs to a stream and has a number in it; with run seed S, episode n of stream
// s starts from derive_seed(S, s, n) (core/random/rng.h). Two numberings use it:
// - per environment (training): a batch's environment k is stream k, and its j-th episode is
//   episode j of that stream;
// - evaluation (`uavmarl eval`, Python): one stream, kEvalStream, whose episodes are numbered
//   0, 1, 2, ...; a batch of E environments deals them round-robin, environment k playing
//   k, k + E, k + 2E, ...
// Either way a seed depends on the episode's place in the run, never on threads or on the
// order in which environments happen to be stepped.
#pragma once

#include <cstdint>

#include "core/random/rng.h"

namespace uavmarl {

inline constexpr uint64_t kEvalStream = 0x6576616c;  // "eval"

enum class EpisodeNumbering : uint8_t {
  kPerEnvironment,  // environment k's j-th episode: episode j of stream k
  kEvaluation,      // environment k's j-th episode: episode k + jE of kEvalStream
};

inline uint64_t episode_seed(uint64_t seed, uint64_t stream, uint64_t episode) {
  return derive_seed(seed, stream, episode);
}

// Evaluation episode EPISODE of a run seeded SEED (`uavmarl eval --seed SEED`).
inline uint64_t evaluation_episode_seed(uint64_t seed, uint64_t episode) {
  return episode_seed(seed, kEvalStream, episode);
}

}  // namespace uavmarl
