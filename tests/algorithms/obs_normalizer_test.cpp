// algorithms/common/obs_normalizer.h: the running moments are those of every sample seen,
// however the samples were split into batches; the scale applied is the frozen one; clipping
// and the variance floor; the state round-trips.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/common/obs_normalizer.h"
#include "core/error.h"
#include "core/random/rng.h"

namespace uavmarl {
namespace {

nn::Matrix<float> random_batch(int rows, int cols, uint64_t seed) {
  Rng rng(seed);
  nn::Matrix<float> m(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) m(r, c) = static_cast<float>(r + 3.0 * (rng.uniform() - 0.5));
  }
  return m;
}

TEST(ObsNormalizer, IsTheIdentityUntilFrozen) {
  ObsNormalizer norm(3);
  const nn::Matrix<float> batch = random_batch(3, 10, 1);
  norm.update(batch);
  nn::Matrix<float> out(3, 10);
  norm.apply(batch, out);
  EXPECT_EQ(out, batch);
}

TEST(ObsNormalizer, MomentsAreThoseOfAllSamplesWhateverTheBatches) {
  const nn::Matrix<float> all = random_batch(4, 300, 2);
  ObsNormalizer one(4), three(4);
  one.update(all);
  three.update(all.leftCols(7));
  three.update(all.middleCols(7, 200));
  three.update(all.rightCols(93));
  one.freeze();
  three.freeze();
  nn::Matrix<float> a(4, 300), b(4, 300);
  one.apply(all, a);
  three.apply(all, b);
  for (int r = 0; r < 4; ++r) {
    double mean = 0, sq = 0;
    for (int c = 0; c < 300; ++c) mean += all(r, c);
    mean /= 300;
    for (int c = 0; c < 300; ++c) sq += (all(r, c) - mean) * (all(r, c) - mean);
    const double std = std::sqrt(sq / 300);
    EXPECT_NEAR(one.state().mean[r], mean, 1e-9);
    EXPECT_NEAR(three.state().mean[r], mean, 1e-9);
    EXPECT_NEAR(three.state().m2[r], sq, 1e-6);
    // Standardised: mean 0, std 1.
    double out_mean = 0, out_sq = 0;
    for (int c = 0; c < 300; ++c) out_mean += a(r, c);
    out_mean /= 300;
    for (int c = 0; c < 300; ++c) out_sq += (a(r, c) - out_mean) * (a(r, c) - out_mean);
    EXPECT_NEAR(out_mean, 0.0, 1e-5);
    EXPECT_NEAR(std::sqrt(out_sq / 300), 1.0, 1e-5);
    EXPECT_NEAR(a(r, 5), (all(r, 5) - mean) / std, 1e-4);
    for (int c = 0; c < 300; ++c) EXPECT_NEAR(a(r, c), b(r, c), 1e-5);
  }
}

TEST(ObsNormalizer, ConstantFeaturesMapToZeroAndOutliersAreClipped) {
  nn::Matrix<float> batch(2, 100);
  for (int c = 0; c < 100; ++c) {
    batch(0, c) = 0.25f;                      // constant: variance 0, floored
    batch(1, c) = c % 2 == 0 ? 1.0f : -1.0f;  // mean 0, std 1
  }
  ObsNormalizer norm(2);
  norm.update(batch);
  norm.freeze();
  nn::Matrix<float> probe(2, 2);
  probe << 0.25f, 0.26f, 3.0f, -50.0f;
  nn::Matrix<float> out(2, 2);
  norm.apply(probe, out);
  EXPECT_FLOAT_EQ(out(0, 0), 0.0f);
  EXPECT_NEAR(out(0, 1), 0.01f / std::sqrt(ObsNormalizer::kMinVariance), 1e-4);
  EXPECT_FLOAT_EQ(out(1, 0), 3.0f);
  EXPECT_FLOAT_EQ(out(1, 1), -ObsNormalizer::kClip);
}

TEST(ObsNormalizer, AppliesToAPrefixOfItsFeatures) {
  const nn::Matrix<float> batch = random_batch(5, 50, 3);
  ObsNormalizer norm(5);
  norm.update(batch);
  norm.freeze();
  nn::Matrix<float> full(5, 50), prefix(3, 50);
  norm.apply(batch, full);
  norm.apply(batch.topRows(3), prefix);
  EXPECT_EQ(prefix, full.topRows(3));
}

TEST(ObsNormalizer, StateRoundTripsToTheSameScale) {
  const nn::Matrix<float> batch = random_batch(3, 40, 4);
  ObsNormalizer norm(3);
  norm.update(batch);
  norm.freeze();
  ObsNormalizer copy(3);
  copy.set_state(norm.state());
  nn::Matrix<float> a(3, 40), b(3, 40);
  norm.apply(batch, a);
  copy.apply(batch, b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(ObsNormalizer(4).set_state(norm.state()), RunError);
}

}  // namespace
}  // namespace uavmarl
