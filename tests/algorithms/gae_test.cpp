// GAE against values worked out by hand.
#include "algorithms/common/gae.h"

#include <gtest/gtest.h>

#include <vector>

namespace uavmarl {
namespace {

TEST(Gae, LambdaOneIsDiscountedReturnMinusValue) {
  // gamma 0.5, lambda 1, no episode end, bootstrap V(s_3) = 8:
  // returns: G2 = 3 + 0.5*8 = 7; G1 = 2 + 0.5*7 = 5.5; G0 = 1 + 0.5*5.5 = 3.75.
  const std::vector<float> r{1, 2, 3}, v{1, 1, 1}, next{1, 1, 8};
  const std::vector<uint8_t> end{0, 0, 0};
  std::vector<float> a(3), target(3);
  compute_gae(r, v, next, end, 0.5, 1.0, a, target);
  EXPECT_FLOAT_EQ(target[2], 7.0f);
  EXPECT_FLOAT_EQ(target[1], 5.5f);
  EXPECT_FLOAT_EQ(target[0], 3.75f);
  EXPECT_FLOAT_EQ(a[0], 2.75f);
}

TEST(Gae, LambdaWeightsTheTdErrors) {
  // gamma 0.9, lambda 0.5: delta = r + 0.9 next - v.
  // delta1 = 1 + 0.9*2 - 1 = 1.8; delta0 = 0 + 0.9*1 - 2 = -1.1.
  // A1 = 1.8; A0 = -1.1 + 0.45*1.8 = -0.29.
  const std::vector<float> r{0, 1}, v{2, 1}, next{1, 2};
  const std::vector<uint8_t> end{0, 0};
  std::vector<float> a(2), target(2);
  compute_gae(r, v, next, end, 0.9, 0.5, a, target);
  EXPECT_NEAR(a[1], 1.8, 1e-6);
  EXPECT_NEAR(a[0], -0.29, 1e-6);
  EXPECT_NEAR(target[0], 1.71, 1e-6);
}

TEST(Gae, EpisodeEndStopsTheRecursion) {
  // Step 1 terminates (next value 0); step 2 starts a new episode.
  const std::vector<float> r{1, 1, 1}, v{0, 0, 0}, next{5, 0, 4};
  const std::vector<uint8_t> end{0, 1, 0};
  std::vector<float> a(3), target(3);
  compute_gae(r, v, next, end, 1.0, 1.0, a, target);
  EXPECT_FLOAT_EQ(a[2], 5.0f);  // 1 + 4
  EXPECT_FLOAT_EQ(a[1], 1.0f);  // terminated: no bootstrap, nothing from step 2
  // Step 0: delta0 = 1 + 5 - 0 = 6 plus A1 = 1 -> 7.
  EXPECT_FLOAT_EQ(a[0], 7.0f);
}

TEST(Gae, TruncationBootstrapsFromTheFinalObservation) {
  // A time-out at step 0: its next value is V(final obs) = 10, and the recursion stops.
  const std::vector<float> r{0, 0}, v{1, 1}, next{10, 3};
  const std::vector<uint8_t> end{1, 0};
  std::vector<float> a(2), target(2);
  compute_gae(r, v, next, end, 0.5, 1.0, a, target);
  EXPECT_FLOAT_EQ(a[0], 4.0f);  // 0 + 0.5*10 - 1
  EXPECT_FLOAT_EQ(target[0], 5.0f);
}

TEST(Gae, MismatchedLengthsAreRejected) {
  std::vector<float> r{1}, v{1, 2}, next{1}, a(1), t(1);
  std::vector<uint8_t> end{0};
  EXPECT_THROW(compute_gae(r, v, next, end, 0.9, 1.0, a, t), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl
