#include "core/nn/init.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavmarl::nn {
namespace {

TEST(WeightInit, NormalSamplerHasZeroMeanAndUnitVariance) {
  Rng rng(17);
  NormalSampler normal(rng);
  constexpr int kDraws = 200000;
  double sum = 0;
  double sum_sq = 0;
  int beyond_two_sigma = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = normal.next();
    sum += z;
    sum_sq += z * z;
    if (std::abs(z) > 2) ++beyond_two_sigma;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / kDraws, 1.0, 0.01);
  EXPECT_NEAR(static_cast<double>(beyond_two_sigma) / kDraws, 0.0455, 0.003);
}

TEST(WeightInit, DrawsAreDeterministicForASeed) {
  Rng a(5);
  Rng b(5);
  Matrix<float> x(4, 3);
  Matrix<float> y(4, 3);
  normc_init<float>(a, 1.0f, x);
  normc_init<float>(b, 1.0f, y);
  EXPECT_EQ(x, y);
}

TEST(WeightInit, NormcGivesEveryOutputUnitNormStd) {
  // RLlib: out *= std / sqrt(out.pow(2).sum(1)) on a torch [out, in] weight: rows.
  Rng rng(3);
  Matrix<double> w(512, 48);
  normc_init<double>(rng, 0.01, w);
  for (Index r = 0; r < w.rows(); ++r) EXPECT_NEAR(w.row(r).norm(), 0.01, 1e-15);
  // Columns are not normalised.
  EXPECT_GT(std::abs(w.col(0).norm() - 0.01), 1e-3);
  Matrix<float> f(256, 512);
  normc_init<float>(rng, 1.0f, f);
  for (Index r = 0; r < f.rows(); ++r) EXPECT_NEAR(f.row(r).norm(), 1.0f, 1e-5f);
}

TEST(WeightInit, XavierUniformStaysWithinItsBound) {
  Rng rng(8);
  Matrix<double> w(5, 256);
  xavier_uniform_init<double>(rng, w);
  const double bound = std::sqrt(6.0 / (5 + 256));
  EXPECT_LE(w.cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.9 * bound);
  EXPECT_NEAR(w.mean(), 0.0, 0.01);
}

}  // namespace
}  // namespace uavmarl::nn
