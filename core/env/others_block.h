// The "others" block of an observation (core/env/RULES.md section 7: each other UAV's last-known
// offset and the age of that sighting, nearest first, ties by id) computed in vector
// registers for fleets of up to kOthersLanes UAVs: the keys, sorted by a bitonic network,
// the order they give and the interleaved output, with no scattered stores. It gives the same bits
// as the scalar path of observation.cpp (same keys, same float operations in the same order) and is
// only compiled where the build targets AVX2 (AVX-512 for 16 lanes), where GCC's generic vector
// shuffles become a permute or two; elsewhere kOthersLanes is 0 and the scalar path runs.
// tests/core/env/observation_reference_test.cpp and others_block_test.cpp check both against a
// plain sort.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "core/env/env.h"

namespace uavmarl::others_block {

#if defined(__AVX512F__)
inline constexpr int kOthersLanes = 16;
#elif defined(__AVX2__)
inline constexpr int kOthersLanes = 8;
#else
inline constexpr int kOthersLanes = 0;
#endif

template <int L>
struct Vectors {
  typedef int32_t Int __attribute__((vector_size(4 * L)));
  typedef uint32_t Uint __attribute__((vector_size(4 * L)));
  typedef float Float __attribute__((vector_size(4 * L)));
};

// Shuffle masks, built at compile time into static tables (a vector built lane by lane
// in the loop would be rebuilt on every call). In GCC's two-input __builtin_shuffle(a, b,
// m), lane k takes element m[k] of the concatenation a|b.
template <int L>
struct MaskTables {
  using Row = std::array<int32_t, L>;
  // Deinterleaving 3L ints (x, y, step per sighting) held in v0|v1|v2: component C of
  // lane j is element 3j + C. first: from v0|v1 where 3j + C < 2L; second: that, or v2.
  std::array<Row, 3> first{}, second{};
  // Interleaving x|y|age (each L lanes) into the 3L floats of output vector K: element e
  // is slot (K L + e) / 3, component (K L + e) % 3. xy: from x|y; with_age: that, or age.
  std::array<Row, 3> xy{}, with_age{};
  Row lane{};  // lane[j] = j

  // Bitonic sorting network over L lanes: at stage S lane i meets lane partner[S][i] and
  // keeps the larger of the two where take_max[S][i] is -1, the smaller where 0.
  static constexpr int kStages = [] {
    int stages = 0;
    for (int k = 2; k <= L; k *= 2) {
      for (int j = k / 2; j >= 1; j /= 2) ++stages;
    }
    return stages;
  }();
  std::array<Row, kStages> partner{}, take_max{};

  constexpr MaskTables() {
    int stage = 0;
    for (int k = 2; k <= L; k *= 2) {
      for (int j = k / 2; j >= 1; j /= 2, ++stage) {
        for (int i = 0; i < L; ++i) {
          const int other = i ^ j;
          const bool ascending = (i & k) == 0;
          partner[stage][i] = other;
          take_max[stage][i] = (ascending ? i > other : i < other) ? -1 : 0;
        }
      }
    }
    for (int c = 0; c < 3; ++c) {
      for (int j = 0; j < L; ++j) {
        const bool in_first = 3 * j + c < 2 * L;
        first[c][j] = in_first ? 3 * j + c : 0;
        second[c][j] = in_first ? j : 3 * j + c - 2 * L + L;
      }
    }
    for (int k = 0; k < 3; ++k) {
      for (int e = 0; e < L; ++e) {
        const int slot = (k * L + e) / 3, c = (k * L + e) % 3;
        xy[k][e] = c == 0 ? slot : c == 1 ? slot + L : 0;
        with_age[k][e] = c == 2 ? slot + L : e;
      }
    }
    for (int j = 0; j < L; ++j) lane[j] = j;
  }
};

template <int L>
inline constexpr MaskTables<L> kMasks{};

template <class V, class T>
inline V load(const T* from) {
  V v;
  std::memcpy(&v, from, sizeof(V));
  return v;
}

// Writes the 3 (n - 1) floats of UAV SELF's others block to OUT, n <= L. SEEN: SELF's
// row of sightings (n of them), followed by READABLE - n more that may be read (the next
// rows): with L of them readable the row is loaded in place, else through a padded copy.
// OUT_ROOM: how many floats may be written at OUT, at least 3 (n - 1); with 3 L of them
// the block is stored whole, its last slots over floats the caller writes afterwards.
template <int L>
inline void write_others(const Sighting* seen, int readable, int n, int self, Cell at, int step,
                         float offset_x, float offset_y, float inv_max_steps, float* out,
                         int out_room) {
  using Int = typename Vectors<L>::Int;
  using Uint = typename Vectors<L>::Uint;
  using Float = typename Vectors<L>::Float;
  const MaskTables<L>& m = kMasks<L>;
  static_assert(sizeof(Sighting) == 3 * sizeof(int32_t));

  // The row as L sightings, 3 L ints (lanes past n are masked below).
  alignas(64) int32_t padded[3 * L];
  const char* row = reinterpret_cast<const char*>(seen);
  if (readable < L) {
    std::fill(padded, padded + 3 * L, 0);
    std::memcpy(padded, seen, sizeof(Sighting) * n);
    row = reinterpret_cast<const char*>(padded);
  }
  const Int v0 = load<Int>(row), v1 = load<Int>(row + sizeof(Int)),
            v2 = load<Int>(row + 2 * sizeof(Int));
  auto component = [&](int c) {
    const Int from_v0_v1 = __builtin_shuffle(v0, v1, load<Int>(m.first[c].data()));
    return __builtin_shuffle(from_v0_v1, v2, load<Int>(m.second[c].data()));
  };
  const Int x = component(0), y = component(1), seen_step = component(2);

  // Keys: squared distance, then id (unique); the UAV itself and the padding take the
  // largest key, so they sort last, self at n - 1.
  const Int iota = load<Int>(m.lane.data());
  const Int dx = x - at.x;
  const Int dy = y - at.y;
  Uint keys = ((Uint)(dx * dx + dy * dy) << kRankIdBits) | (Uint)iota;
  keys |= (Uint)((iota >= n) | (iota == self));

  // Sorted by a bitonic network; the ids in the low bits give the order (order[a] = the
  // UAV at rank a; self and the padding, at n - 1 and after, are not written).
  for (int stage = 0; stage < MaskTables<L>::kStages; ++stage) {
    const Uint met = __builtin_shuffle(keys, load<Uint>(m.partner[stage].data()));
    const Uint smaller = keys < met ? keys : met;
    const Uint larger = keys < met ? met : keys;
    keys = load<Int>(m.take_max[stage].data()) ? larger : smaller;
  }
  const Int order = (Int)(keys & kRankIdMask);

  const Float fx = __builtin_convertvector(dx, Float) * offset_x;
  const Float fy = __builtin_convertvector(dy, Float) * offset_y;
  const Float age = __builtin_convertvector(step - seen_step, Float) * inv_max_steps;
  const Float sx = __builtin_shuffle(fx, order);
  const Float sy = __builtin_shuffle(fy, order);
  const Float sage = __builtin_shuffle(age, order);
  alignas(64) float interleaved[3 * L];
  float* to = out_room >= 3 * L ? out : interleaved;
  for (int k = 0; k < 3; ++k) {
    const Float xy = __builtin_shuffle(sx, sy, load<Int>(m.xy[k].data()));
    const Float v = __builtin_shuffle(xy, sage, load<Int>(m.with_age[k].data()));
    std::memcpy(to + k * L, &v, sizeof(Float));
  }
  if (to == interleaved) std::copy(interleaved, interleaved + 3 * (n - 1), out);
}

// write_others with the narrowest vectors that hold N lanes; N <= kOthersLanes.
inline void write_others_vectorised(const Sighting* seen, int readable, int n, int self, Cell at,
                                    int step, float offset_x, float offset_y, float inv_max_steps,
                                    float* out, int out_room) {
  if constexpr (kOthersLanes >= 16) {
    if (n > 8) {
      write_others<16>(seen, readable, n, self, at, step, offset_x, offset_y, inv_max_steps, out,
                       out_room);
      return;
    }
  }
  if constexpr (kOthersLanes >= 8) {
    write_others<8>(seen, readable, n, self, at, step, offset_x, offset_y, inv_max_steps, out,
                    out_room);
  }
}

}  // namespace uavmarl::others_block
