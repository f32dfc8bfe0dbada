// Finite-difference checks for core/nn in double precision: central differences
// (f(x + h) - f(x - h)) / 2h, compared to the analytic gradient by the norm-wise relative
// error |a - n| / (|a| + |n|), which is ~1e-9 for a correct gradient at h = 1e-5.
#pragma once

#include <gtest/gtest.h>

#include <functional>

#include "core/nn/init.h"
#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn::testing {

using MatrixD = Matrix<double>;

inline constexpr double kStep = 1e-5;
inline constexpr double kTolerance = 1e-6;

// dLOSS/dVALUES by central differences, perturbing VALUES in place (restored after).
inline MatrixD numerical_gradient(const std::function<double()>& loss, MatrixRef<double> values) {
  MatrixD grad(values.rows(), values.cols());
  for (Index c = 0; c < values.cols(); ++c) {
    for (Index r = 0; r < values.rows(); ++r) {
      const double saved = values(r, c);
      values(r, c) = saved + kStep;
      const double up = loss();
      values(r, c) = saved - kStep;
      const double down = loss();
      values(r, c) = saved;
      grad(r, c) = (up - down) / (2 * kStep);
    }
  }
  return grad;
}

inline double relative_error(const ConstMatrixRef<double>& analytic,
                             const ConstMatrixRef<double>& numeric) {
  const double scale = analytic.norm() + numeric.norm();
  return scale == 0.0 ? 0.0 : (analytic - numeric).norm() / scale;
}

// Asserts that ANALYTIC matches the numerical gradient of LOSS with respect to VALUES.
inline void expect_gradient(const std::function<double()>& loss, MatrixRef<double> values,
                            const ConstMatrixRef<double>& analytic, const char* what) {
  const MatrixD numeric = numerical_gradient(loss, values);
  ASSERT_EQ(analytic.rows(), numeric.rows()) << what;
  ASSERT_EQ(analytic.cols(), numeric.cols()) << what;
  EXPECT_GT(numeric.norm(), 1e-8) << what << ": the check would be vacuous";
  EXPECT_LT(relative_error(analytic, numeric), kTolerance) << what;
}

// Entries drawn from a normal distribution times SCALE, deterministic for SEED.
inline MatrixD random_matrix(Index rows, Index cols, std::uint64_t seed, double scale = 1.0) {
  Rng rng(seed);
  MatrixD m(rows, cols);
  fill_normal<double>(rng, m);
  return m * scale;
}

// The same, rounded to float: the inputs of the float layers' tests.
inline Matrix<float> random_float(Index rows, Index cols, std::uint64_t seed, double scale = 1.0) {
  return random_matrix(rows, cols, seed, scale).cast<float>();
}

}  // namespace uavmarl::nn::testing
