#include "core/nn/activation.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;

TEST(Activation, ParsesRllibNames) {
  EXPECT_EQ(parse_activation("tanh"), Activation::kTanh);
  EXPECT_EQ(parse_activation("relu"), Activation::kRelu);
  EXPECT_EQ(parse_activation("linear"), Activation::kIdentity);
  EXPECT_EQ(parse_activation("identity"), Activation::kIdentity);
  EXPECT_EQ(activation_name(Activation::kTanh), "tanh");
  try {
    parse_activation("swish");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("swish"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("linear, relu, tanh"), std::string::npos);
  }
}

TEST(Activation, ValuesOfTanhAndRelu) {
  MatrixD z(1, 3);
  z << -2.0, 0.0, 1.5;
  MatrixD y = z;
  activate<double>(Activation::kRelu, y);
  EXPECT_EQ(y(0, 0), 0.0);
  EXPECT_EQ(y(0, 1), 0.0);
  EXPECT_EQ(y(0, 2), 1.5);
  y = z;
  activate<double>(Activation::kTanh, y);
  EXPECT_NEAR(y(0, 0), std::tanh(-2.0), 1e-15);
  EXPECT_NEAR(y(0, 2), std::tanh(1.5), 1e-15);
  y = z;
  activate<double>(Activation::kIdentity, y);
  EXPECT_EQ(y, z);
}

// Element-wise: d act(z) / dz from the output, against central differences of act.
class ActivationBackward : public ::testing::TestWithParam<Activation> {};

TEST_P(ActivationBackward, MatchesFiniteDifferencesAwayFromKinks) {
  const Activation activation = GetParam();
  MatrixD z(2, 4);
  z << -2.0, -0.7, -0.1, 0.3, 0.6, 1.1, 2.4, -1.3;
  const MatrixD weights = testing::random_matrix(2, 4, 9);
  const auto loss = [&] {
    MatrixD y = z;
    activate<double>(activation, y);
    return (y.array() * weights.array()).sum();
  };
  MatrixD y = z;
  activate<double>(activation, y);
  MatrixD grad_z(2, 4);
  activation_backward<double>(activation, y, weights, grad_z);
  testing::expect_gradient(loss, z, grad_z, "activation");
}

INSTANTIATE_TEST_SUITE_P(All, ActivationBackward,
                         ::testing::Values(Activation::kIdentity, Activation::kTanh,
                                           Activation::kRelu));

TEST(Activation, ReluGradientIsZeroAtTheKinkAsInTorch) {
  MatrixD y = MatrixD::Zero(1, 1);
  MatrixD grad(1, 1);
  activation_backward<double>(Activation::kRelu, y, MatrixD::Ones(1, 1), grad);
  EXPECT_EQ(grad(0, 0), 0.0);
}

TEST(Activation, BackwardMayWorkInPlace) {
  MatrixD y(1, 2);
  y << 0.5, -0.25;
  MatrixD grad(1, 2);
  grad << 2.0, 4.0;
  activation_backward<double>(Activation::kTanh, y, grad, grad);
  EXPECT_DOUBLE_EQ(grad(0, 0), 2.0 * (1 - 0.25));
  EXPECT_DOUBLE_EQ(grad(0, 1), 4.0 * (1 - 0.0625));
}

}  // namespace
}  // namespace uavmarl::nn
