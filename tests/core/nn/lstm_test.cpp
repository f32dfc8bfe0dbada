#include "core/nn/lstm.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;

constexpr Index kInput = 3;
constexpr Index kHidden = 4;
constexpr Index kSequences = 3;
constexpr Index kSteps = 4;

// Time-major mask: sequence 0 is real throughout, sequence 1 has 2 real steps then padding
// (RLlib's layout), sequence 2 has a padded step in the middle.
std::vector<std::uint8_t> test_mask() {
  std::vector<std::uint8_t> mask(kSteps * kSequences);
  const int real[kSequences][kSteps] = {{1, 1, 1, 1}, {1, 1, 0, 0}, {1, 0, 1, 1}};
  for (Index t = 0; t < kSteps; ++t) {
    for (Index s = 0; s < kSequences; ++s) mask[t * kSequences + s] = real[s][t];
  }
  return mask;
}

struct LstmCase {
  ParameterSet<double> params;
  Lstm<double> lstm;
  MatrixD input = testing::random_matrix(kInput, kSteps* kSequences, 31);
  MatrixD h0 = testing::random_matrix(kHidden, kSequences, 32, 0.5);
  MatrixD c0 = testing::random_matrix(kHidden, kSequences, 33, 0.5);
  MatrixD output_grad = testing::random_matrix(kHidden, kSteps* kSequences, 34);
  std::vector<std::uint8_t> mask = test_mask();

  LstmCase() : lstm(params, "lstm", kInput, kHidden, true) {
    Rng rng(35);
    lstm.init_pytorch_default(rng);
  }

  MatrixD forward() { return lstm.forward(input, h0, c0, mask); }
  double loss() { return (forward().array() * output_grad.array()).sum(); }
};

TEST(Lstm, GradientsOfWeightsStatesAndInputsMatchFiniteDifferences) {
  LstmCase c;
  c.params.zero_grad();
  c.forward();
  c.lstm.backward(c.output_grad);
  const MatrixD w_ih = c.lstm.input_weight().grad;
  const MatrixD w_hh = c.lstm.recurrent_weight().grad;
  const MatrixD bias = c.lstm.bias().grad;
  const MatrixD input = c.lstm.input_grad();
  const MatrixD h0 = c.lstm.initial_h_grad();
  const MatrixD c0 = c.lstm.initial_c_grad();
  const auto loss = [&] { return c.loss(); };
  testing::expect_gradient(loss, c.lstm.input_weight().value, w_ih, "weight_ih");
  testing::expect_gradient(loss, c.lstm.recurrent_weight().value, w_hh, "weight_hh");
  testing::expect_gradient(loss, c.lstm.bias().value, bias, "bias");
  testing::expect_gradient(loss, c.h0, h0, "h0");
  testing::expect_gradient(loss, c.c0, c0, "c0");
  testing::expect_gradient(loss, c.input, input, "input");
}

TEST(Lstm, PaddedStepsOutputZeroAndGetNoGradient) {
  LstmCase c;
  const MatrixD y = c.forward();
  c.params.zero_grad();
  c.lstm.backward(c.output_grad);
  for (Index col = 0; col < kSteps * kSequences; ++col) {
    if (c.mask[col] != 0) continue;
    EXPECT_EQ(y.col(col).cwiseAbs().maxCoeff(), 0.0) << "column " << col;
    EXPECT_EQ(c.lstm.input_grad().col(col).cwiseAbs().maxCoeff(), 0.0) << "column " << col;
  }
}

TEST(Lstm, PaddedStepLeavesTheStateForLaterRealSteps) {
  LstmCase c;
  const MatrixD y = c.forward();
  // Sequence 2 without its padded step 1: a 3-step sequence of its real inputs.
  ParameterSet<double> params;
  Lstm<double> alone(params, "lstm", kInput, kHidden, false);
  params.copy_values_from(c.params);
  MatrixD x(kInput, 3);
  x << c.input.col(0 * kSequences + 2), c.input.col(2 * kSequences + 2),
      c.input.col(3 * kSequences + 2);
  const MatrixD y_alone = alone.forward(x, c.h0.col(2), c.c0.col(2));
  EXPECT_LT((y_alone.col(0) - y.col(0 * kSequences + 2)).norm(), 1e-14);
  EXPECT_LT((y_alone.col(1) - y.col(2 * kSequences + 2)).norm(), 1e-14);
  EXPECT_LT((y_alone.col(2) - y.col(3 * kSequences + 2)).norm(), 1e-14);
  EXPECT_LT((alone.final_h().col(0) - c.lstm.final_h().col(2)).norm(), 1e-14);
}

TEST(Lstm, FinalStateIsTheStateAfterTheLastRealStep) {
  LstmCase c;
  c.forward();
  // Sequence 1 is real for 2 steps: its final state is h_1, the output of step 1.
  const MatrixD y = c.lstm.output();
  EXPECT_LT((c.lstm.final_h().col(1) - y.col(1 * kSequences + 1)).norm(), 1e-15);
  EXPECT_LT((c.lstm.final_h().col(0) - y.col(3 * kSequences + 0)).norm(), 1e-15);
}

TEST(Lstm, StepEqualsTheSequenceForwardOneStepAtATime) {
  LstmCase c;
  const MatrixD y = c.lstm.forward(c.input, c.h0, c.c0);  // no mask: every step real
  MatrixD h = c.h0;
  MatrixD cell = c.c0;
  for (Index t = 0; t < kSteps; ++t) {
    c.lstm.step(c.input.middleCols(t * kSequences, kSequences), h, cell, h, cell);  // in place
    EXPECT_LT((h - y.middleCols(t * kSequences, kSequences)).norm(), 1e-14) << "step " << t;
  }
  EXPECT_LT((h - c.lstm.final_h()).norm(), 1e-14);
  EXPECT_LT((cell - c.lstm.final_c()).norm(), 1e-14);
}

TEST(Lstm, StepFollowsTheTorchGateOrder) {
  // One unit, one input: gates i, f, g, o from rows 0..3 of W_ih; W_hh and b zero.
  ParameterSet<double> params;
  Lstm<double> lstm(params, "lstm", 1, 1, false);
  lstm.input_weight().value << 0.5, -1.0, 2.0, 0.25;
  MatrixD x(1, 1);
  x << 1.0;
  MatrixD h = MatrixD::Zero(1, 1);
  MatrixD c(1, 1);
  c << 0.3;
  MatrixD h_out(1, 1);
  MatrixD c_out(1, 1);
  lstm.step(x, h, c, h_out, c_out);
  const auto sigmoid = [](double v) { return 1.0 / (1.0 + std::exp(-v)); };
  const double want_c = sigmoid(-1.0) * 0.3 + sigmoid(0.5) * std::tanh(2.0);
  EXPECT_NEAR(c_out(0, 0), want_c, 1e-15);
  EXPECT_NEAR(h_out(0, 0), sigmoid(0.25) * std::tanh(want_c), 1e-15);
}

TEST(Lstm, SequenceMaskFollowsSeqLens) {
  const std::vector<int> seq_lens = {3, 1};
  std::vector<std::uint8_t> mask(6);
  sequence_mask(seq_lens, 3, mask);
  EXPECT_EQ(mask, (std::vector<std::uint8_t>{1, 1, 1, 0, 1, 0}));
  std::vector<std::uint8_t> wrong(5);
  EXPECT_THROW(sequence_mask(seq_lens, 3, wrong), std::invalid_argument);
}

TEST(Lstm, DefaultInitIsTorchUniform) {
  ParameterSet<double> params;
  Lstm<double> lstm(params, "lstm", 8, 16, false);
  Rng rng(2);
  lstm.init_pytorch_default(rng);
  const double k = 1.0 / std::sqrt(16.0);
  EXPECT_LE(lstm.input_weight().value.cwiseAbs().maxCoeff(), k);
  EXPECT_LE(lstm.recurrent_weight().value.cwiseAbs().maxCoeff(), k);
  EXPECT_LE(lstm.bias().value.cwiseAbs().maxCoeff(), 2 * k);  // bias_ih + bias_hh
  EXPECT_GT(lstm.bias().value.cwiseAbs().maxCoeff(), k / 4);
  EXPECT_EQ(params[0].name, "lstm/weight_ih");
  EXPECT_EQ(params[0].value.rows(), 64);
}

TEST(Lstm, ShapesAreChecked) {
  LstmCase c;
  EXPECT_THROW(c.lstm.forward(c.input.leftCols(5), c.h0, c.c0), std::invalid_argument);
  const std::vector<std::uint8_t> short_mask(3, 1);
  EXPECT_THROW(c.lstm.forward(c.input, c.h0, c.c0, short_mask), std::invalid_argument);
  EXPECT_THROW(c.lstm.forward(c.input, c.h0, c.c0.leftCols(2)), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::nn
