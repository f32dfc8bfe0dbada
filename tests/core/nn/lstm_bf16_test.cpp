// The LSTM in mixed precision (core/nn/lstm.h, Precision::kBf16): every product follows
// Dense's batch rule (bf16 above kFp32MaxBatch columns): a training chunk's chunk-wide
// products run in bf16 and agree with fp32 to a few bf16 units; the recurrent products of
// each step and step() itself take bf16 only for more than 16 sequences or agents; a chunk
// of at most 16 columns runs fp32 throughout; a double layer ignores the request. Skipped
// where the CPU cannot run bf16.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/gemm.h"
#include "core/nn/lstm.h"
#include "core/nn/precision.h"
#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

constexpr double kUnitRoundoff = 1.0 / 256;  // bf16's 2^-8

#define SKIP_WITHOUT_BF16()                                                                        \
  if (!detected_cpu_features().bf16_usable()) {                                                    \
    GTEST_SKIP() << "this CPU cannot run bf16 products (" << detected_cpu_features().isa() << ")"; \
  }

// ppo-lstm's layout at its defaults' scale: 20 steps of 13 sequences (one minibatch part),
// time-major, the last sequence padded after 7 steps.
constexpr Index kInput = 64, kHidden = 32, kSteps = 20, kSequences = 13;

using testing::random_float;

struct Layer {
  ParameterSet<float> params;
  Lstm<float> lstm;
  Layer(Precision precision) : lstm(params, "lstm", kInput, kHidden, true, precision) {
    Rng rng(51);
    lstm.init_pytorch_default(rng);
  }
};

struct Chunk {
  Matrix<float> input, h0, c0, output_grad;
  std::vector<std::uint8_t> mask;
  Chunk(Index steps, Index sequences)
      : input(random_float(kInput, steps * sequences, 52)),
        h0(random_float(kHidden, sequences, 53) * 0.5f),
        c0(random_float(kHidden, sequences, 54) * 0.5f),
        output_grad(random_float(kHidden, steps * sequences, 55)),
        mask(steps * sequences, 1) {
    for (Index t = 7; t < steps; ++t) mask[t * sequences + sequences - 1] = 0;
  }
};

// The outputs and every gradient of one forward and backward.
struct Pass {
  Matrix<float> output, input_grad, h0_grad, c0_grad;
  std::vector<Matrix<float>> param_grads;
};

Pass run(Layer& layer, const Chunk& chunk) {
  layer.params.zero_grad();
  Pass pass;
  pass.output = layer.lstm.forward(chunk.input, chunk.h0, chunk.c0, chunk.mask);
  layer.lstm.backward(chunk.output_grad);
  pass.input_grad = layer.lstm.input_grad();
  pass.h0_grad = layer.lstm.initial_h_grad();
  pass.c0_grad = layer.lstm.initial_c_grad();
  for (std::size_t t = 0; t < layer.params.size(); ++t) {
    pass.param_grads.push_back(layer.params[t].grad);
  }
  return pass;
}

double relative(const Matrix<float>& got, const Matrix<float>& want) {
  return (got - want).norm() / want.norm();
}

// Rounding errors of about u per product compound through the 20 steps, with random
// signs: the relative (Frobenius) error stays a few u; the tolerance is Bf16Mlp's, 10 u.
TEST(Bf16Lstm, ForwardAndBackwardAgreeWithF32) {
  SKIP_WITHOUT_BF16();
  Layer f32(Precision::kF32), bf16(Precision::kBf16);
  const Chunk chunk(kSteps, kSequences);
  const Pass want = run(f32, chunk), got = run(bf16, chunk);
  EXPECT_NE(got.output, want.output) << "not rounded to bf16?";
  EXPECT_LT(relative(got.output, want.output), 10 * kUnitRoundoff);
  EXPECT_LT(relative(got.input_grad, want.input_grad), 10 * kUnitRoundoff);
  EXPECT_LT(relative(got.h0_grad, want.h0_grad), 10 * kUnitRoundoff);
  EXPECT_LT(relative(got.c0_grad, want.c0_grad), 10 * kUnitRoundoff);
  for (std::size_t t = 0; t < want.param_grads.size(); ++t) {
    EXPECT_NE(got.param_grads[t], want.param_grads[t]) << f32.params[t].name;
    EXPECT_LT(relative(got.param_grads[t], want.param_grads[t]), 10 * kUnitRoundoff)
        << f32.params[t].name;
  }
}

// With a zero input W_ih x is exactly zero in either precision, so the gates come from the
// recurrent products alone. With 13 sequences (ppo-lstm's minibatch part) those have 13
// columns, fp32 in a bf16 layer too: f32's bits. With 24 they are a bf16 batch: close to
// f32, not its bits.
TEST(Bf16Lstm, RecurrentProductsFollowTheBatchRule) {
  SKIP_WITHOUT_BF16();
  for (const Index sequences : {kSequences, Index{24}}) {
    Layer f32(Precision::kF32), bf16(Precision::kBf16);
    Chunk chunk(kSteps, sequences);
    chunk.input.setZero();
    const Matrix<float> want = f32.lstm.forward(chunk.input, chunk.h0, chunk.c0, chunk.mask);
    const Matrix<float> got = bf16.lstm.forward(chunk.input, chunk.h0, chunk.c0, chunk.mask);
    if (bf16_batch(Precision::kBf16, sequences)) {
      EXPECT_NE(got, want) << sequences;
      EXPECT_LT(relative(got, want), 10 * kUnitRoundoff) << sequences;
    } else {
      EXPECT_EQ(got, want) << sequences;
    }
  }
}

// The same Chunk's backward with 24 sequences, every product in bf16: within 10 u of f32.
TEST(Bf16Lstm, BackwardWithBf16RecurrentProductsAgreesWithF32) {
  SKIP_WITHOUT_BF16();
  Layer f32(Precision::kF32), bf16(Precision::kBf16);
  const Chunk chunk(kSteps, 24);
  const Pass want = run(f32, chunk), got = run(bf16, chunk);
  EXPECT_LT(relative(got.h0_grad, want.h0_grad), 10 * kUnitRoundoff);
  EXPECT_LT(relative(got.c0_grad, want.c0_grad), 10 * kUnitRoundoff);
  EXPECT_LT(relative(got.input_grad, want.input_grad), 10 * kUnitRoundoff);
  for (std::size_t t = 0; t < want.param_grads.size(); ++t) {
    EXPECT_LT(relative(got.param_grads[t], want.param_grads[t]), 10 * kUnitRoundoff)
        << f32.params[t].name;
  }
}

// step(): sampling 32 agents is a bf16 batch (close to f32, not its bits); acting for a
// fleet of 8 is fp32 (f32's bits).
TEST(Bf16Lstm, StepFollowsTheBatchRule) {
  SKIP_WITHOUT_BF16();
  Layer f32(Precision::kF32), bf16(Precision::kBf16);
  for (const Index agents : {Index{32}, Index{8}}) {
    const Matrix<float> x = random_float(kInput, agents, 56);
    const Matrix<float> h = random_float(kHidden, agents, 57),
                        c = random_float(kHidden, agents, 58);
    Matrix<float> h32(kHidden, agents), c32(kHidden, agents), h16(kHidden, agents),
        c16(kHidden, agents);
    f32.lstm.step(x, h, c, h32, c32);
    bf16.lstm.step(x, h, c, h16, c16);
    if (bf16_batch(Precision::kBf16, agents)) {
      EXPECT_NE(h16, h32) << agents;
      EXPECT_LT(relative(h16, h32), 10 * kUnitRoundoff) << agents;
      EXPECT_LT(relative(c16, c32), 10 * kUnitRoundoff) << agents;
    } else {
      EXPECT_EQ(h16, h32) << agents;
      EXPECT_EQ(c16, c32) << agents;
    }
  }
}

// 4 steps of 4 sequences: 16 columns, an acting-sized batch (gemm.h), fp32 throughout.
TEST(Bf16Lstm, SmallChunkRunsF32) {
  SKIP_WITHOUT_BF16();
  Layer f32(Precision::kF32), bf16(Precision::kBf16);
  const Chunk chunk(4, 4);
  ASSERT_FALSE(bf16_batch(Precision::kBf16, 4 * 4));
  const Pass want = run(f32, chunk), got = run(bf16, chunk);
  EXPECT_EQ(got.output, want.output);
  EXPECT_EQ(got.input_grad, want.input_grad);
  for (std::size_t t = 0; t < want.param_grads.size(); ++t) {
    EXPECT_EQ(got.param_grads[t], want.param_grads[t]) << f32.params[t].name;
  }
}

// Runs everywhere: bf16 is float-only, as for Dense.
TEST(Bf16Lstm, DoubleLayerIgnoresBf16) {
  ParameterSet<double> params;
  const Lstm<double> lstm(params, "lstm", 3, 4, true, Precision::kBf16);
  EXPECT_EQ(lstm.precision(), Precision::kF32);
}

}  // namespace
}  // namespace uavmarl::nn
