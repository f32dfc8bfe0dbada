// core/env/others_block.h: the vectorised others block against a plain sort, for every
// fleet size it takes, with the row loaded in place or through its padded copy, and
// stored whole or only its 3 (N - 1) floats when the caller's room is short.
#include "core/env/others_block.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/random/rng.h"

namespace uavmarl {
namespace {

constexpr float kSentinel = -12345.0f;

// The rule (core/env/RULES.md section 7): others by squared distance of their last-known cell,
// then id; each as dx * offset_x, dy * offset_y, age * inv_max_steps.
std::vector<float> plain_others(const std::vector<Sighting>& row, int self, Cell at, int step,
                                float ox, float oy, float inv_max_steps) {
  std::vector<std::pair<int64_t, int>> order;
  for (int j = 0; j < static_cast<int>(row.size()); ++j) {
    if (j == self) continue;
    const int64_t dx = row[j].cell.x - at.x, dy = row[j].cell.y - at.y;
    order.push_back({dx * dx + dy * dy, j});
  }
  std::sort(order.begin(), order.end());
  std::vector<float> out;
  for (const auto& [d2, j] : order) {
    out.push_back(static_cast<float>(row[j].cell.x - at.x) * ox);
    out.push_back(static_cast<float>(row[j].cell.y - at.y) * oy);
    out.push_back(static_cast<float>(step - row[j].step) * inv_max_steps);
  }
  return out;
}

TEST(OthersBlock, EqualsAPlainSortForEveryFleetItTakes) {
  if (others_block::kOthersLanes == 0) GTEST_SKIP() << "built without AVX2: the scalar path runs";
  Rng rng(7);
  const float ox = 1.0f / 30.0f, oy = 1.0f / 30.0f, inv_max_steps = 1.0f / 500.0f;
  int compared = 0;
  for (int n = 1; n <= others_block::kOthersLanes; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      // A small grid makes equal distances (ties by id) common.
      const int side = trial % 2 == 0 ? 5 : 30;
      const int lanes = others_block::kOthersLanes;
      std::vector<Sighting> rows(static_cast<size_t>(n + lanes));  // this row, then more
      for (Sighting& s : rows) {
        s.cell = {static_cast<int>(rng.below(side)), static_cast<int>(rng.below(side))};
        s.step = static_cast<int>(rng.below(400));
      }
      const int self = static_cast<int>(rng.below(n));
      const Cell at = rows[self].cell;
      const int step = 400;
      const std::vector<Sighting> row(rows.begin(), rows.begin() + n);
      const std::vector<float> expected = plain_others(row, self, at, step, ox, oy, inv_max_steps);
      const int need = 3 * (n - 1);
      // readable: just the row (padded copy) or enough for any width (loaded in place);
      // room: exactly the block, or three floats per lane of the widest vectors (whole).
      for (int readable : {n, n + lanes}) {
        for (int room : {need, 3 * lanes}) {
          std::vector<float> out(static_cast<size_t>(std::max(room, need)) + 8, kSentinel);
          others_block::write_others_vectorised(rows.data(), readable, n, self, at, step, ox, oy,
                                                inv_max_steps, out.data(), room);
          ASSERT_TRUE(std::equal(expected.begin(), expected.end(), out.begin()))
              << "n " << n << " self " << self << " readable " << readable << " room " << room;
          for (size_t k = static_cast<size_t>(room); k < out.size(); ++k) {
            ASSERT_EQ(out[k], kSentinel) << "wrote past its room: n " << n << " float " << k;
          }
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, others_block::kOthersLanes * 200 * 4);
}

}  // namespace
}  // namespace uavmarl
