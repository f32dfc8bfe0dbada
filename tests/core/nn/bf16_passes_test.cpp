// The fused passes of a bf16 dense layer (bf16_passes.h) against the unfused passes they
// replace, the bf16 rounding's vector path against its portable loop, and the product
// that writes its result over C against the one that adds to it.
#include "core/nn/bf16_passes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/nn/dense.h"
#include "core/nn/precision.h"
#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::random_float;

bool same_bits(const Bf16Matrix& a, const Bf16Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), a.rows() * a.cols() * sizeof(std::uint16_t)) == 0;
}

bool same_bits(const Matrix<float>& a, const Matrix<float>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// vcvtneps2bf16 (chosen at run time) and the portable loop round every normal value, ties,
// infinities and NaN alike; lengths with and without a tail past the 16-wide vectors.
TEST(Bf16Rounding, VectorPathGivesThePortableBits) {
  if (!detected_cpu_features().avx512_bf16) {
    GTEST_SKIP() << "no avx512_bf16: convert_to_bf16 is the portable loop";
  }
  std::vector<float> in;
  const Matrix<float> random = random_float(1, 1000, 1, 100.0);
  in.assign(random.data(), random.data() + random.size());
  for (const float tie : {1.0f + 1.0f / 256, 1.0f + 3.0f / 256, -(1.0f + 1.0f / 256)}) {
    in.push_back(tie);
  }
  in.push_back(std::numeric_limits<float>::infinity());
  in.push_back(-std::numeric_limits<float>::infinity());
  in.push_back(std::numeric_limits<float>::quiet_NaN());
  in.push_back(std::numeric_limits<float>::max());
  in.push_back(std::numeric_limits<float>::min());  // smallest normal
  in.push_back(0.0f);
  in.push_back(-0.0f);
  for (const std::size_t n : {in.size(), std::size_t{16}, std::size_t{15}, std::size_t{33}}) {
    std::vector<std::uint16_t> vector(n), portable(n);
    convert_to_bf16(in.data(), static_cast<Index>(n), vector.data());
    convert_to_bf16_portable(in.data(), static_cast<Index>(n), portable.data());
    EXPECT_EQ(vector, portable) << n << " values";
  }
}

// The unfused forward: bias broadcast, product added onto it, activation, rounding.
struct UnfusedForward {
  Matrix<float> y;
  Bf16Matrix y16;
  UnfusedForward(Activation activation, const Matrix<float>& product, const Vector<float>& bias) {
    y = product;
    y.colwise() += bias;
    activate<float>(activation, y);
    y16.assign(y);
  }
};

TEST(Bf16Passes, BiasActivateGivesTheUnfusedBits) {
  const Index rows = 130, cols = 37;  // a column length with a tail past the vectors
  const Matrix<float> product = random_float(rows, cols, 2);
  const Vector<float> bias = random_float(rows, 1, 3);
  for (const Activation a : {Activation::kIdentity, Activation::kTanh, Activation::kRelu}) {
    const UnfusedForward want(a, product, bias);
    Matrix<float> y = product;
    Bf16Matrix y16;
    bias_activate_bf16(a, bias, y, &y16);
    EXPECT_TRUE(same_bits(y, want.y)) << activation_name(a);
    EXPECT_TRUE(same_bits(y16, want.y16)) << activation_name(a);
    Matrix<float> without = product;  // no bf16 copy asked for: the same fp32 output
    bias_activate_bf16(a, bias, without, nullptr);
    EXPECT_TRUE(same_bits(without, want.y)) << activation_name(a);
  }
}

// dz16 has the bits of rounding the unfused dz; the bias gradient is the unfused row sum
// up to the order of the fp32 additions: within 2^-20 of the sum of |dz| per row.
TEST(Bf16Passes, ActivationBackwardMatchesTheUnfusedPasses) {
  const Index rows = 130, cols = 129;
  const Matrix<float> y = random_float(rows, cols, 4).array().tanh().matrix();
  const Matrix<float> dy = random_float(rows, cols, 5);
  const Vector<float> bias_grad0 = random_float(rows, 1, 6);
  Vector<float> scratch;
  for (const Activation a : {Activation::kIdentity, Activation::kTanh, Activation::kRelu}) {
    Matrix<float> dz(rows, cols);
    activation_backward<float>(a, y, dy, dz);
    Bf16Matrix want16;
    want16.assign(dz);
    const Vector<float> want_bias = bias_grad0 + dz.rowwise().sum();
    const Vector<double> bound =
        (bias_grad0.cast<double>().cwiseAbs() + dz.cast<double>().cwiseAbs().rowwise().sum()) *
        std::ldexp(1.0, -20);
    Vector<float> bias_grad = bias_grad0;
    Bf16Matrix dz16;
    activation_backward_bf16(a, y, dy, bias_grad, dz16, scratch);
    EXPECT_TRUE(same_bits(dz16, want16)) << activation_name(a);
    const Vector<double> error = (bias_grad - want_bias).cast<double>().cwiseAbs();
    EXPECT_TRUE((error.array() <= bound.array()).all())
        << activation_name(a) << ": worst " << (error.array() / bound.array()).maxCoeff()
        << " of the bound";
  }
}

#define SKIP_WITHOUT_BF16()                                                                        \
  if (!detected_cpu_features().bf16_usable()) {                                                    \
    GTEST_SKIP() << "this CPU cannot run bf16 products (" << detected_cpu_features().isa() << ")"; \
  }

// set_product_bf16 over C (whatever it held, a block of a larger matrix) gives the bits of
// add_product_bf16 onto a zero C, for every transposition, and add_product_bf16 onto C0
// the bits of that product plus C0.
TEST(Bf16Passes, ProductWrittenOverCEqualsProductAddedToZero) {
  SKIP_WITHOUT_BF16();
  const Index m = 96, n = 40, k = 72;
  for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
    for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
      const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
      Bf16Matrix a, b;
      a.assign(ta ? random_float(k, m, 7) : random_float(m, k, 7));
      b.assign(tb ? random_float(n, k, 8) : random_float(k, n, 8));
      Matrix<float> added = Matrix<float>::Zero(m + 2, n);
      add_product_bf16(a, op_a, b, op_b, added.topRows(m));
      Matrix<float> set = random_float(m + 2, n, 9);
      const Matrix<float> untouched = set.bottomRows(2);
      set_product_bf16(a, op_a, b, op_b, set.topRows(m));
      EXPECT_TRUE(same_bits(set.topRows(m), added.topRows(m))) << "ta " << ta << " tb " << tb;
      EXPECT_TRUE(same_bits(set.bottomRows(2), untouched)) << "rows past C were written";
      // Adding onto C0 is writing, then adding C0: the unfused layer's product onto its
      // broadcast bias and the fused one's bias added after give the same bits.
      const Matrix<float> c0 = random_float(m, n, 10);
      Matrix<float> onto = c0;
      add_product_bf16(a, op_a, b, op_b, onto);
      EXPECT_TRUE(same_bits(onto, Matrix<float>(set.topRows(m) + c0)))
          << "ta " << ta << " tb " << tb;
    }
  }
}

// A tanh layer fed the previous layer's bf16 output computes what it computes from the
// fp32 input it rounds itself, forward and backward, bit for bit.
TEST(Bf16Passes, LayerTakingABf16InputGivesTheBitsOfRoundingItself) {
  SKIP_WITHOUT_BF16();
  const Index in = 64, out = 48, batch = 40;
  ParameterSet<float> params;
  Dense<float> own(params, "own", in, out, Activation::kTanh, true, Precision::kBf16);
  Dense<float> given(params, "given", in, out, Activation::kTanh, true, Precision::kBf16);
  own.weight().value = random_float(out, in, 10);
  own.bias().value = random_float(out, 1, 11);
  given.weight().value = own.weight().value;
  given.bias().value = own.bias().value;
  const Matrix<float> x = random_float(in, batch, 12), g = random_float(out, batch, 13);
  Bf16Matrix x16;
  x16.assign(x);
  params.zero_grad();
  EXPECT_TRUE(same_bits(Matrix<float>(own.forward(x)), Matrix<float>(given.forward(x, &x16))));
  own.backward(g);
  given.backward(g);
  EXPECT_TRUE(same_bits(own.weight().grad, given.weight().grad));
  EXPECT_TRUE(same_bits(own.bias().grad, given.bias().grad));
  EXPECT_TRUE(same_bits(Matrix<float>(own.input_grad()), Matrix<float>(given.input_grad())));
  EXPECT_EQ(own.output_bf16(), nullptr);  // not asked for
  own.set_bf16_output(true);
  own.forward(x);
  ASSERT_NE(own.output_bf16(), nullptr);
  Bf16Matrix want;
  want.assign(own.output());
  EXPECT_TRUE(same_bits(*own.output_bf16(), want));
  EXPECT_THROW(given.forward(x.leftCols(batch - 1), &x16), std::invalid_argument);
}

// The padded inner sizes (48, 37) are checked against fp32 by precision_test.cpp
// (Bf16Dense.ForwardAndBackwardWithinTheRoundingBound).

}  // namespace
}  // namespace uavmarl::nn
