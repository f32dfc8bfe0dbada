#include "core/nn/dense.h"

#include <gtest/gtest.h>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;
using testing::random_matrix;

// L = sum(R .* y): dL/dy = R.
struct DenseCase {
  ParameterSet<double> params;
  Dense<double> layer;
  MatrixD input;
  MatrixD output_grad;

  DenseCase(Activation activation, Index in, Index out, Index batch)
      : layer(params, "dense", in, out, activation, true),
        input(random_matrix(in, batch, 1)),
        output_grad(random_matrix(out, batch, 2)) {
    layer.weight().value = random_matrix(out, in, 3, 0.5);
    layer.bias().value = random_matrix(out, 1, 4, 0.5);
    if (activation == Activation::kRelu) keep_away_from_kink();
  }

  // ReLU is not differentiable at 0: move pre-activations that are close to it.
  void keep_away_from_kink() {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const MatrixD z = (layer.weight().value * input).colwise() + layer.bias().value.col(0);
      if (z.cwiseAbs().minCoeff() >= 0.05) return;
      for (Index c = 0; c < z.cols(); ++c) {
        if (z.col(c).cwiseAbs().minCoeff() < 0.05) input(attempt % input.rows(), c) += 0.13;
      }
    }
    FAIL() << "could not move the pre-activations away from 0";
  }

  double loss() { return (layer.forward(input).array() * output_grad.array()).sum(); }

  void run_backward() {
    params.zero_grad();
    layer.forward(input);
    layer.backward(output_grad);
  }
};

class DenseGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(DenseGradient, WeightsBiasAndInputMatchFiniteDifferences) {
  DenseCase c(GetParam(), 7, 5, 4);
  c.run_backward();
  const MatrixD weight_grad = c.layer.weight().grad;
  const MatrixD bias_grad = c.layer.bias().grad;
  const MatrixD input_grad = c.layer.input_grad();
  const auto loss = [&] { return c.loss(); };
  testing::expect_gradient(loss, c.layer.weight().value, weight_grad, "weight");
  testing::expect_gradient(loss, c.layer.bias().value, bias_grad, "bias");
  testing::expect_gradient(loss, c.input, input_grad, "input");
}

INSTANTIATE_TEST_SUITE_P(Activations, DenseGradient,
                         ::testing::Values(Activation::kIdentity, Activation::kTanh,
                                           Activation::kRelu));

TEST(Dense, ForwardIsActivationOfAffineMap) {
  DenseCase c(Activation::kTanh, 3, 2, 5);
  const MatrixD want = ((c.layer.weight().value * c.input).colwise() + c.layer.bias().value.col(0))
                           .array()
                           .tanh()
                           .matrix();
  EXPECT_LT((MatrixD(c.layer.forward(c.input)) - want).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Dense, BackwardAccumulatesUntilZeroGrad) {
  DenseCase c(Activation::kTanh, 4, 3, 6);
  c.run_backward();
  const MatrixD once = c.layer.weight().grad;
  c.layer.forward(c.input);
  c.layer.backward(c.output_grad);
  EXPECT_LT((c.layer.weight().grad - 2 * once).cwiseAbs().maxCoeff(), 1e-12);
  c.params.zero_grad();
  EXPECT_EQ(c.layer.weight().grad.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Dense, FirstLayerComputesNoInputGradient) {
  ParameterSet<float> params;
  Dense<float> layer(params, "first", 4, 3, Activation::kRelu, false);
  const Matrix<float> x = Matrix<float>::Ones(4, 5);
  layer.forward(x);
  layer.backward(Matrix<float>::Ones(3, 5));
  EXPECT_EQ(layer.input_grad().size(), 0);
  EXPECT_FALSE(layer.needs_input_grad());
}

TEST(Dense, RegistersWeightAndBiasWithTorchShapes) {
  ParameterSet<float> params;
  Dense<float> layer(params, "actor/0", 48, 512, Activation::kTanh, false);
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(params[0].name, "actor/0/weight");
  EXPECT_EQ(params[0].value.rows(), 512);
  EXPECT_EQ(params[0].value.cols(), 48);
  EXPECT_EQ(params[1].name, "actor/0/bias");
  EXPECT_EQ(params[1].value.rows(), 512);
  EXPECT_EQ(params[1].value.cols(), 1);
}

TEST(Dense, InputMayBeAMapOfRowMajorObservations) {
  // The simulator writes batch x obs_dim row-major: that is obs_dim x batch column-major.
  ParameterSet<float> params;
  Dense<float> layer(params, "d", 3, 2, Activation::kIdentity, false);
  layer.weight().value << 1, 2, 3, 4, 5, 6;
  const std::vector<float> observations = {1, 0, 0, /* agent 1 */ 0, 1, 1};
  const ConstMatrixMap<float> batch(observations.data(), 3, 2);
  const Matrix<float> y = layer.forward(batch);
  EXPECT_EQ(y(0, 0), 1);
  EXPECT_EQ(y(1, 0), 4);
  EXPECT_EQ(y(0, 1), 5);
  EXPECT_EQ(y(1, 1), 11);
}

TEST(Dense, WrongInputShapeIsRejected) {
  ParameterSet<float> params;
  Dense<float> layer(params, "d", 3, 2, Activation::kIdentity, false);
  EXPECT_THROW(layer.forward(Matrix<float>::Ones(4, 2)), std::invalid_argument);
  layer.forward(Matrix<float>::Ones(3, 2));
  EXPECT_THROW(layer.backward(Matrix<float>::Ones(2, 3)), std::invalid_argument);
}

TEST(Dense, SharedParametersGiveTheSameOutputsWithOwnBuffers) {
  ParameterSet<float> params;
  Dense<float> layer(params, "d", 3, 4, Activation::kTanh, false);
  Rng rng(5);
  layer.init_normc(rng, 1.0f);
  Dense<float> acting = layer.share_parameters();
  const Matrix<float> x = Matrix<float>::Random(3, 6);
  const Matrix<float> y = layer.forward(x);
  EXPECT_EQ(Matrix<float>(acting.forward(x.leftCols(2))), y.leftCols(2));
  EXPECT_NE(acting.output().data(), layer.output().data());
  EXPECT_EQ(&acting.weight(), &layer.weight());
}

}  // namespace
}  // namespace uavmarl::nn
