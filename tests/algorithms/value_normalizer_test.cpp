// MAPPO's value normaliser (algorithms/common/value_normalizer.h): the running mean and
// variance of a known sequence fed in batches, the variance floor, de-normalising a
// normalised value gives it back, and its state restores to the same bits.
#include "algorithms/common/value_normalizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace uavmarl {
namespace {

TEST(ValueNormalizer, IsTheIdentityBeforeAnyUpdate) {
  const ValueNormalizer norm;
  EXPECT_EQ(norm.mean(), 0.0);
  EXPECT_EQ(norm.std(), 1.0);
  EXPECT_EQ(norm.normalize(3.5f), 3.5f);
  EXPECT_EQ(norm.denormalize(-2.25f), -2.25f);
}

TEST(ValueNormalizer, RunningMomentsOfAKnownSequenceInBatches) {
  // 1..10: mean 5.5, population variance (10^2 - 1) / 12 = 8.25, in uneven batches.
  const std::vector<float> all = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  ValueNormalizer norm;
  norm.update(std::span(all).subspan(0, 3));
  EXPECT_DOUBLE_EQ(norm.mean(), 2.0);
  EXPECT_DOUBLE_EQ(norm.variance(), 2.0 / 3.0);
  norm.update(std::span(all).subspan(3, 1));
  norm.update(std::span(all).subspan(4, 6));
  EXPECT_EQ(norm.count(), 10.0);
  EXPECT_DOUBLE_EQ(norm.mean(), 5.5);
  EXPECT_DOUBLE_EQ(norm.variance(), 8.25);
  EXPECT_DOUBLE_EQ(norm.std(), std::sqrt(8.25));
  EXPECT_FLOAT_EQ(norm.normalize(5.5f), 0.0f);
  EXPECT_FLOAT_EQ(norm.normalize(10.0f), static_cast<float>(4.5 / std::sqrt(8.25)));

  ValueNormalizer once;  // one batch: the same moments
  once.update(all);
  EXPECT_DOUBLE_EQ(once.mean(), norm.mean());
  EXPECT_DOUBLE_EQ(once.variance(), norm.variance());
}

TEST(ValueNormalizer, FloorsTheVarianceOfConstantTargets) {
  ValueNormalizer norm;
  const std::vector<float> constant(50, -7.0f);
  norm.update(constant);
  EXPECT_DOUBLE_EQ(norm.mean(), -7.0);
  EXPECT_EQ(norm.variance(), 0.0);
  EXPECT_DOUBLE_EQ(norm.std(), 0.1);  // sqrt(1e-2)
  EXPECT_FLOAT_EQ(norm.normalize(-6.0f), 10.0f);
}

TEST(ValueNormalizer, DenormalizeUndoesNormalize) {
  ValueNormalizer norm;
  const std::vector<float> targets = {-290.0f, 12.5f, 3.0f, 180.0f, -45.25f, 0.0f};
  norm.update(targets);
  // Up to the rounding of the normalised value to float: a few ulps of std + |x|.
  for (const float x : {-300.0f, -1.0f, 0.0f, 0.5f, 42.0f, 290.0f}) {
    EXPECT_NEAR(norm.denormalize(norm.normalize(x)), x, 4e-7 * (norm.std() + std::abs(x))) << x;
  }
  std::vector<float> out(targets.size());
  norm.normalize(targets, out);
  double mean = 0;
  for (const float x : out) mean += x;
  EXPECT_NEAR(mean / out.size(), 0.0, 1e-6);
}

TEST(ValueNormalizer, StateRestoresTheSameBits) {
  ValueNormalizer norm;
  norm.update(std::vector<float>{1.5f, -2.0f, 8.0f});
  ValueNormalizer copy;
  copy.set_state(norm.state());
  for (const float x : {-3.0f, 0.25f, 9.0f}) {
    const float a = norm.normalize(x), b = copy.normalize(x);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
    const float c = norm.denormalize(x), d = copy.denormalize(x);
    EXPECT_EQ(std::memcmp(&c, &d, sizeof c), 0);
  }
}

}  // namespace
}  // namespace uavmarl
