#include "core/nn/grad_clip.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavmarl::nn {
namespace {

// Two tensors whose gradients together have norm 13: (3, 4) and (12).
ParameterSet<double> thirteen() {
  ParameterSet<double> params;
  params.add("a", 2, 1).grad << 3.0, 4.0;
  params.add("b", 1, 1).grad << 12.0;
  return params;
}

TEST(GradClip, NormIsOverAllTensorsTogether) {
  EXPECT_DOUBLE_EQ(global_grad_norm(thirteen()), 13.0);
}

TEST(GradClip, ScalesByClipOverNormPlusEpsilon) {
  ParameterSet<double> params = thirteen();
  EXPECT_DOUBLE_EQ(clip_by_global_norm(params, 6.5), 13.0);
  const double factor = 6.5 / (13.0 + 1e-6);
  EXPECT_DOUBLE_EQ(params[0].grad(0, 0), 3.0 * factor);
  EXPECT_DOUBLE_EQ(params[0].grad(1, 0), 4.0 * factor);
  EXPECT_DOUBLE_EQ(params[1].grad(0, 0), 12.0 * factor);
  EXPECT_NEAR(global_grad_norm(params), 6.5, 1e-6);
}

TEST(GradClip, LeavesSmallGradientsAlone) {
  ParameterSet<double> params = thirteen();
  EXPECT_DOUBLE_EQ(clip_by_global_norm(params, 40.0), 13.0);
  EXPECT_EQ(params[0].grad(0, 0), 3.0);
  EXPECT_EQ(params[1].grad(0, 0), 12.0);
}

TEST(GradClip, FloatNormOfALargeSetIsAccurate) {
  ParameterSet<float> params;
  params.add("w", 512, 256).grad.setConstant(0.001f);
  params.add("b", 3, 1).grad.setZero();
  const double want = 0.001f * std::sqrt(512.0 * 256.0);
  EXPECT_NEAR(global_grad_norm(params), want, 1e-7 * want);
}

}  // namespace
}  // namespace uavmarl::nn
