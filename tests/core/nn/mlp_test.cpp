#include "core/nn/mlp.h"

#include <gtest/gtest.h>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;

MlpSpec small_spec(Activation hidden) {
  MlpSpec spec;
  spec.input_size = 6;
  spec.hidden_sizes = {9, 7, 5};
  spec.output_size = 3;
  spec.hidden_activation = hidden;
  spec.needs_input_grad = true;
  return spec;
}

class MlpGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpGradient, EveryParameterAndTheInputMatchFiniteDifferences) {
  ParameterSet<double> params;
  Mlp<double> net(params, "net", small_spec(GetParam()));
  Rng rng(11);
  net.init_normc(rng, 1.0, 0.5);
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].value.cols() == 1)
      params[i].value =
          testing::random_matrix(params[i].value.rows(), 1, 20 + i, 0.1);  // nonzero biases
  }
  MatrixD input = testing::random_matrix(6, 5, 12);
  const MatrixD output_grad = testing::random_matrix(3, 5, 13);
  const auto loss = [&] { return (net.forward(input).array() * output_grad.array()).sum(); };

  params.zero_grad();
  net.forward(input);
  net.backward(output_grad);
  const MatrixD input_grad = net.input_grad();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const MatrixD analytic = params[i].grad;
    testing::expect_gradient(loss, params[i].value, analytic, params[i].name.c_str());
  }
  testing::expect_gradient(loss, input, input_grad, "input");
}

// Random weights put no pre-activation exactly at ReLU's kink.
INSTANTIATE_TEST_SUITE_P(Hidden, MlpGradient,
                         ::testing::Values(Activation::kTanh, Activation::kRelu));

TEST(Mlp, LayersFollowTheHiddenSizesWithALinearOutput) {
  ParameterSet<float> params;
  MlpSpec spec{48, {512, 256, 128}, 5};
  Mlp<float> actor(params, "actor", spec);
  ASSERT_EQ(actor.num_layers(), 4u);
  EXPECT_EQ(actor.input_size(), 48);
  EXPECT_EQ(actor.output_size(), 5);
  EXPECT_EQ(actor.layer(0).activation(), Activation::kTanh);
  EXPECT_EQ(actor.layer(3).activation(), Activation::kIdentity);
  EXPECT_EQ(actor.layer(1).input_size(), 512);
  EXPECT_FALSE(actor.layer(0).needs_input_grad());
  EXPECT_TRUE(actor.layer(1).needs_input_grad());
  EXPECT_EQ(params.size(), 8u);
  EXPECT_EQ(params[6].name, "actor/3/weight");
  EXPECT_EQ(params.num_scalars(), 48 * 512 + 512 + 512 * 256 + 256 + 256 * 128 + 128 + 128 * 5 + 5);
}

TEST(Mlp, NoHiddenLayersIsOneLinearLayer) {
  ParameterSet<float> params;
  Mlp<float> net(params, "linear", MlpSpec{4, {}, 2});
  EXPECT_EQ(net.num_layers(), 1u);
  EXPECT_THROW(Mlp<float>(params, "bad", MlpSpec{4, {0}, 2}), std::invalid_argument);
}

TEST(Mlp, NormcInitGivesRllibRowNorms) {
  ParameterSet<double> params;
  Mlp<double> net(params, "actor", MlpSpec{48, {64, 32}, 5});
  Rng rng(3);
  net.init_normc(rng, 1.0, 0.01);
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    const double want = l + 1 == net.num_layers() ? 0.01 : 1.0;
    const MatrixD& w = net.layer(l).weight().value;
    for (Index r = 0; r < w.rows(); ++r) EXPECT_NEAR(w.row(r).norm(), want, 1e-12);
    EXPECT_EQ(net.layer(l).bias().value.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Mlp, SharedTrunkWithTwoHeadsBackpropagatesTheSumOfTheirGradients) {
  // ppo-large: trunk with activated output, logits and value heads on top.
  ParameterSet<double> params;
  MlpSpec trunk_spec{4, {6}, 5, Activation::kTanh, Activation::kTanh};
  Mlp<double> trunk(params, "trunk", trunk_spec);
  Dense<double> logits(params, "pi", 5, 3, Activation::kIdentity, true);
  Dense<double> value(params, "vf", 5, 1, Activation::kIdentity, true);
  Rng rng(4);
  trunk.init_normc(rng, 1.0, 1.0);
  logits.init_normc(rng, 1.0);
  value.init_normc(rng, 1.0);
  const MatrixD x = testing::random_matrix(4, 3, 5);
  const MatrixD r_pi = testing::random_matrix(3, 3, 6);
  const MatrixD r_v = testing::random_matrix(1, 3, 7);
  const auto loss = [&] {
    trunk.forward(x);
    return (logits.forward(trunk.output()).array() * r_pi.array()).sum() +
           (value.forward(trunk.output()).array() * r_v.array()).sum();
  };
  params.zero_grad();
  loss();
  logits.backward(r_pi);
  value.backward(r_v);
  MatrixD trunk_grad = logits.input_grad();
  trunk_grad += value.input_grad();
  trunk.backward(trunk_grad);
  const MatrixD analytic = trunk.layer(0).weight().grad;
  testing::expect_gradient(loss, trunk.layer(0).weight().value, analytic, "trunk weight");
}

}  // namespace
}  // namespace uavmarl::nn
