// nn.precision: resolving it on CPUs with and without bf16 dot products (features injected, so
// these run on every machine), bf16 rounding, and the bf16 products and layers against fp32
// (skipped where the CPU cannot run bf16).
//
// Tolerances come from bf16's 8-bit significand: rounding to nearest makes each operand's
// relative error at most u = 2^-8. A product of two rounded operands is then off by at
// most (2u + u^2) |x y|, and fp32 accumulation over k terms adds at most k 2^-24 of
// sum |x y|, so |C_bf16 - C| <= (2u + u^2 + k 2^-24) (|A| |B|) element by element: the
// bound the product and single-layer tests check, with kBf16Bound = 2.1 u for k <= 1024.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/nn/dense.h"
#include "core/nn/gemm.h"
#include "core/nn/mlp.h"
#include "core/nn/precision.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/nn/paper_actor.h"

namespace uavmarl::nn {
namespace {

constexpr double kUnitRoundoff = 1.0 / 256;  // 2^-8
constexpr double kBf16Bound = 2.1 * kUnitRoundoff;

CpuFeatures amd_zen3() {  // AVX2 only
  return {};
}
CpuFeatures amd_zen4() {  // avx512_bf16 without a matrix unit
  CpuFeatures f;
  f.avx512f = true;
  f.avx512_bf16 = true;
  return f;
}
CpuFeatures sapphire_rapids() {
  CpuFeatures f = amd_zen4();
  f.amx_tile = f.amx_bf16 = f.amx_os = true;
  return f;
}

TEST(Precision, F32IsAlwaysF32) {
  for (const CpuFeatures& f : {amd_zen3(), amd_zen4(), sapphire_rapids()}) {
    EXPECT_EQ(resolve_precision("f32", f), Precision::kF32);
  }
}

TEST(Precision, AutoTakesBf16WhereTheCpuHasBf16DotProducts) {
  EXPECT_EQ(resolve_precision("auto", amd_zen3()), Precision::kF32);
  EXPECT_EQ(resolve_precision("auto", amd_zen4()), Precision::kBf16);
  EXPECT_EQ(resolve_precision("auto", sapphire_rapids()), Precision::kBf16);
  EXPECT_EQ(resolve_precision("bf16", amd_zen4()), Precision::kBf16);
  EXPECT_EQ(resolve_precision("bf16", sapphire_rapids()), Precision::kBf16);
}

TEST(Precision, Bf16WithoutDotProductsIsRefusedNamingWhatIsMissing) {
  try {
    resolve_precision("bf16", amd_zen3());
    ADD_FAILURE() << "bf16 accepted on " << amd_zen3().isa();
  } catch (const UsageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("avx512_bf16"), std::string::npos) << message;
    EXPECT_NE(message.find("AMX"), std::string::npos) << message;
    EXPECT_NE(message.find("auto"), std::string::npos) << message;
  }
  // AMX in cpuid but not granted by the OS, and no avx512_bf16 to fall back on.
  CpuFeatures no_permission = sapphire_rapids();
  no_permission.amx_os = false;
  no_permission.avx512_bf16 = false;
  EXPECT_EQ(resolve_precision("auto", no_permission), Precision::kF32);
  try {
    resolve_precision("bf16", no_permission);
    ADD_FAILURE() << "bf16 accepted without the OS's permission for AMX";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("did not grant"), std::string::npos) << e.what();
  }
  // With avx512_bf16, a refused AMX permission still leaves bf16 dot products.
  no_permission.avx512_bf16 = true;
  EXPECT_EQ(resolve_precision("bf16", no_permission), Precision::kBf16);
  EXPECT_THROW(resolve_precision("fp16", sapphire_rapids()), UsageError);
}

TEST(Precision, IsaNamesTheBestUnit) {
  EXPECT_EQ(amd_zen3().isa(), "baseline");
  EXPECT_EQ(amd_zen4().isa(), "avx512_bf16");
  EXPECT_EQ(sapphire_rapids().isa(), "amx_bf16");
  EXPECT_FALSE(onednn_version().empty());
}

TEST(Bf16Matrix, RoundsToNearestEven) {
  Matrix<float> x(1, 6);
  // 1 + 2^-8 is halfway between 1 and 1 + 2^-7: ties to even (1); 1 + 3 2^-8 ties up.
  x << 1.0f, 1.0f + 1.0f / 256, 1.0f + 3.0f / 256, -2.5f, std::numeric_limits<float>::infinity(),
      std::numeric_limits<float>::quiet_NaN();
  Bf16Matrix b;
  b.assign(x);
  const Matrix<float> back = b.to_float();
  EXPECT_EQ(back(0), 1.0f);
  EXPECT_EQ(back(1), 1.0f);
  EXPECT_EQ(back(2), 1.0f + 4.0f / 256);
  EXPECT_EQ(back(3), -2.5f);
  EXPECT_EQ(back(4), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(back(5)));
}

#define SKIP_WITHOUT_BF16()                                                                        \
  if (!detected_cpu_features().bf16_usable()) {                                                    \
    GTEST_SKIP() << "this CPU cannot run bf16 products (" << detected_cpu_features().isa() << ")"; \
  }

using testing::random_float;

// |C_bf16 - C| <= kBf16Bound (|A| |B|) for every transposition, with C a block of a larger
// matrix (leading dimension > rows) and C0 != 0 (the product accumulates).
TEST(Bf16Gemm, EveryTranspositionWithinTheRoundingBound) {
  SKIP_WITHOUT_BF16();
  struct Shape {
    Index m, n, k;
  };
  for (const Shape s :
       {Shape{256, 128, 512}, Shape{5, 128, 128}, Shape{48, 33, 7}, Shape{512, 128, 256}}) {
    for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
      for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
        const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
        const Matrix<float> a = ta ? random_float(s.k, s.m, 1) : random_float(s.m, s.k, 1);
        const Matrix<float> b = tb ? random_float(s.n, s.k, 2) : random_float(s.k, s.n, 2);
        const Matrix<float> c0 = random_float(s.m + 3, s.n, 3);
        const Matrix<double> ad = a.cast<double>(), bd = b.cast<double>();
        const Matrix<double> opa = ta ? Matrix<double>(ad.transpose()) : ad;
        const Matrix<double> opb = tb ? Matrix<double>(bd.transpose()) : bd;
        const Matrix<double> want = c0.topRows(s.m).cast<double>() + opa * opb;
        const Matrix<double> bound = kBf16Bound * (opa.cwiseAbs() * opb.cwiseAbs());
        Matrix<float> c = c0;
        add_product<float>(a, op_a, b, op_b, c.topRows(s.m), Precision::kBf16);
        const Matrix<double> error = (c.topRows(s.m).cast<double>() - want).cwiseAbs();
        EXPECT_TRUE((error.array() <= bound.array() + 1e-6).all())
            << s.m << "x" << s.n << "x" << s.k << " ta " << ta << " tb " << tb << ": worst "
            << (error.array() / (bound.array() + 1e-6)).maxCoeff() << " of the bound";
        EXPECT_EQ(c.row(s.m), c0.row(s.m)) << "rows past C were written";
        EXPECT_GT(error.maxCoeff(), 0.0) << "not rounded to bf16?";
      }
    }
  }
}

// A linear dense layer (the rounding bound holds element by element): y, dW, db and dX; at
// 512 inputs, and at inner sizes that are not multiples of 32 (the paper's 48 observations,
// and 37), whose W and input the bf16 forward pads with zeros (dense.cpp).
TEST(Bf16Dense, ForwardAndBackwardWithinTheRoundingBound) {
  SKIP_WITHOUT_BF16();
  struct Case {
    Index in, out, batch;
    std::uint64_t seed;
  };
  for (const Case c : {Case{512, 256, 128, 4}, Case{48, 64, 40, 14}, Case{37, 64, 40, 24}}) {
    ParameterSet<float> params;
    Dense<float> f32(params, "d", c.in, c.out, Activation::kIdentity, true);
    Dense<float> bf16(params, "e", c.in, c.out, Activation::kIdentity, true, Precision::kBf16);
    f32.weight().value = random_float(c.out, c.in, c.seed);
    f32.bias().value = random_float(c.out, 1, c.seed + 1);
    bf16.weight().value = f32.weight().value;
    bf16.bias().value = f32.bias().value;
    const Matrix<float> x = random_float(c.in, c.batch, c.seed + 2);
    const Matrix<float> g = random_float(c.out, c.batch, c.seed + 3);
    const Matrix<double> w_abs = f32.weight().value.cast<double>().cwiseAbs();
    const Matrix<double> x_abs = x.cast<double>().cwiseAbs(), g_abs = g.cast<double>().cwiseAbs();
    params.zero_grad();
    const Matrix<double> y32 = f32.forward(x).cast<double>();
    const Matrix<double> y16 = bf16.forward(x).cast<double>();
    f32.backward(g);
    bf16.backward(g);
    auto within = [](const Matrix<double>& got, const Matrix<double>& want,
                     const Matrix<double>& bound) {
      return ((got - want).cwiseAbs().array() <= bound.array() + 1e-4).all();
    };
    // fp32's own error is far below the bound (2^-24 per term), so compare against it.
    EXPECT_TRUE(within(y16, y32, kBf16Bound * w_abs * x_abs)) << c.in;
    EXPECT_TRUE(within(bf16.weight().grad.cast<double>(), f32.weight().grad.cast<double>(),
                       kBf16Bound * g_abs * x_abs.transpose()))
        << c.in;
    EXPECT_TRUE(within(bf16.input_grad().cast<double>(), f32.input_grad().cast<double>(),
                       kBf16Bound * w_abs.transpose() * g_abs))
        << c.in;
    EXPECT_EQ(bf16.bias().grad, f32.bias().grad) << c.in;  // a sum, not a product: fp32 in both
    EXPECT_NE(y16, y32) << c.in << ": not rounded to bf16?";
  }
}

using Net = testing::PaperActor;

double relative(const Matrix<float>& got, const Matrix<float>& want) {
  return (got - want).norm() / want.norm();
}

// The paper's actor (48 -> 512-256-128 tanh -> 5): rounding errors of about u per product
// compound through 4 layers forward and 4 back, but with random signs, so the relative
// (Frobenius) error stays a few u, not the worst case's sum: the tolerance is 10 u (3.9%).
TEST(Bf16Mlp, ForwardAndBackwardAgreeWithF32) {
  SKIP_WITHOUT_BF16();
  Net f32(Precision::kF32, 9), bf16(Precision::kBf16, 9);
  const Matrix<float> obs = random_float(48, 256, 10), g = random_float(5, 256, 11);
  f32.params.zero_grad();
  bf16.params.zero_grad();
  const Matrix<float> y32 = f32.mlp.forward(obs), y16 = bf16.mlp.forward(obs);
  f32.mlp.backward(g);
  bf16.mlp.backward(g);
  EXPECT_LT(relative(y16, y32), 10 * kUnitRoundoff);
  for (std::size_t t = 0; t < f32.params.size(); ++t) {
    EXPECT_LT(relative(bf16.params[t].grad, f32.params[t].grad), 10 * kUnitRoundoff)
        << f32.params[t].name;
  }
  // Acting batches stay fp32 (dense.cpp): the same bits as the f32 network.
  const Matrix<float> act = obs.leftCols(8);
  EXPECT_EQ(Matrix<float>(bf16.mlp.forward(act)), Matrix<float>(f32.mlp.forward(act)));
}

// bf16 results do not depend on the thread: four replicas run concurrently in a 2-thread
// pool give the bits of one run on this thread.
TEST(Bf16Mlp, SameBitsOnAnyThreadAndThreadCount) {
  SKIP_WITHOUT_BF16();
  const Matrix<float> obs = random_float(48, 128, 12), g = random_float(5, 128, 13);
  auto run = [&](Net& net) {
    net.params.zero_grad();
    Matrix<float> out = net.mlp.forward(obs);
    net.mlp.backward(g);
    return out;
  };
  Net reference(Precision::kBf16, 14);
  const Matrix<float> want = run(reference);
  std::vector<std::unique_ptr<Net>> nets;
  std::vector<Matrix<float>> got(4);
  for (int r = 0; r < 4; ++r) nets.push_back(std::make_unique<Net>(Precision::kBf16, 14));
  tbb::task_arena arena(2);
  arena.execute([&] { tbb::parallel_for(0, 4, [&](int r) { got[r] = run(*nets[r]); }); });
  for (int r = 0; r < 4; ++r) {
    ASSERT_EQ(std::memcmp(got[r].data(), want.data(), want.size() * sizeof(float)), 0) << r;
    for (std::size_t t = 0; t < reference.params.size(); ++t) {
      const Matrix<float>& a = reference.params[t].grad;
      const Matrix<float>& b = nets[r]->params[t].grad;
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0)
          << r << " " << reference.params[t].name;
    }
  }
}

}  // namespace
}  // namespace uavmarl::nn
