// nn.precision = f32_onednn: oneDNN's fp32 matmul for training batches (gemm.h). Its
// products agree with a double reference within fp32's rounding for every transposition
// and with operands that are blocks of larger matrices (a leading dimension past their
// rows); a layer routes batches of more than 16 columns to it and keeps acting batches on
// our kernel; a network gives the same bits on any thread and thread count; and a training
// pass allocates only inside oneDNN, as much every time.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <memory>
#include <vector>

#include "core/nn/dense.h"
#include "core/nn/gemm.h"
#include "core/nn/mlp.h"
#include "core/nn/precision.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/nn/paper_actor.h"
#include "tests/support/allocation_counter.h"

namespace uavmarl::nn {
namespace {

using testing::random_float;

// fp32 accumulation over k terms: |C - C_exact| <= k 2^-24 (|A| |B|) plus the rounding of
// each term, bounded here by (k + 2) 2^-24.
double fp32_bound(Index k) { return (static_cast<double>(k) + 2.0) / (1 << 24); }

TEST(OnednnF32Gemm, EveryTranspositionAndStrideWithinFp32Rounding) {
  struct Shape {
    Index m, n, k;
  };
  for (const Shape s :
       {Shape{256, 128, 512}, Shape{5, 128, 128}, Shape{48, 33, 7}, Shape{1, 40, 9}}) {
    for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
      for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
        const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
        // A and B are the top rows of larger matrices: leading dimensions past their rows.
        const Matrix<float> a_store =
            ta ? random_float(s.k + 2, s.m, 1) : random_float(s.m + 2, s.k, 1);
        const Matrix<float> b_store =
            tb ? random_float(s.n + 5, s.k, 2) : random_float(s.k + 5, s.n, 2);
        const auto a = a_store.topRows(a_store.rows() - 2);
        const auto b = b_store.topRows(b_store.rows() - 5);
        const Matrix<float> c0 = random_float(s.m + 3, s.n, 3);
        const Matrix<double> ad = Matrix<float>(a).cast<double>();
        const Matrix<double> bd = Matrix<float>(b).cast<double>();
        const Matrix<double> opa = ta ? Matrix<double>(ad.transpose()) : ad;
        const Matrix<double> opb = tb ? Matrix<double>(bd.transpose()) : bd;
        const Matrix<double> want = c0.topRows(s.m).cast<double>() + opa * opb;
        const Matrix<double> bound = fp32_bound(s.k) * (c0.topRows(s.m).cast<double>().cwiseAbs() +
                                                        opa.cwiseAbs() * opb.cwiseAbs());
        Matrix<float> c = c0;
        add_product<float>(a, op_a, b, op_b, c.topRows(s.m), Precision::kF32Onednn);
        const Matrix<double> error = (c.topRows(s.m).cast<double>() - want).cwiseAbs();
        EXPECT_TRUE((error.array() <= bound.array() + 1e-12).all())
            << s.m << "x" << s.n << "x" << s.k << " ta " << ta << " tb " << tb << ": worst "
            << (error.array() / (bound.array() + 1e-12)).maxCoeff() << " of the bound";
        EXPECT_EQ(c.row(s.m), c0.row(s.m)) << "rows past C were written";
      }
    }
  }
}

using Net = testing::PaperActor;

// Forward and backward of the paper's actor on BATCH columns; the output, then every grad.
std::vector<Matrix<float>> pass(Net& net, Index batch) {
  const Matrix<float> obs = random_float(48, batch, 12), g = random_float(5, batch, 13);
  net.params.zero_grad();
  std::vector<Matrix<float>> out = {net.mlp.forward(obs)};
  net.mlp.backward(g);
  for (std::size_t t = 0; t < net.params.size(); ++t) out.push_back(net.params[t].grad);
  return out;
}

bool same_bits(const Matrix<float>& a, const Matrix<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(OnednnF32Mlp, TrainingBatchesAgreeWithOurKernelAcrossTheNetwork) {
  Net ours(Precision::kF32, 14), library(Precision::kF32Onednn, 14);
  const auto want = pass(ours, 128), got = pass(library, 128);
  bool all_same = true;
  for (std::size_t i = 0; i < want.size(); ++i) {
    // fp32 sums in another order: a few units of fp32 rounding through 4 layers each way.
    EXPECT_LE((got[i] - want[i]).norm(), 1e-5 * want[i].norm() + 1e-12) << i;
    all_same = all_same && same_bits(got[i], want[i]);
  }
  EXPECT_FALSE(all_same) << "the f32_onednn products did not run (same bits as ours)";
}

TEST(OnednnF32Mlp, ActingBatchesStayOnOurKernel) {
  Net ours(Precision::kF32, 14), library(Precision::kF32Onednn, 14);
  for (const Index batch : {Index{1}, Index{8}, Index{16}}) {
    const auto want = pass(ours, batch), got = pass(library, batch);
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_TRUE(same_bits(got[i], want[i])) << "batch " << batch << ", array " << i;
    }
  }
}

TEST(OnednnF32Mlp, SameBitsOnAnyThreadAndThreadCount) {
  Net reference(Precision::kF32Onednn, 14);
  const auto want = pass(reference, 128);
  std::vector<std::unique_ptr<Net>> nets;
  std::vector<std::vector<Matrix<float>>> got(4);
  for (int r = 0; r < 4; ++r) nets.push_back(std::make_unique<Net>(Precision::kF32Onednn, 14));
  tbb::task_arena arena(2);
  arena.execute([&] { tbb::parallel_for(0, 4, [&](int r) { got[r] = pass(*nets[r], 128); }); });
  for (int r = 0; r < 4; ++r) {
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(same_bits(got[r][i], want[i])) << r;
  }
}

// Heap allocations (operator new on this thread, allocation_counter.h) of one training pass
// of the paper's actor once every shape's primitive exists. Our fp32 kernel makes none.
// oneDNN 2.6's execute builds its argument map and execution context on the heap for each
// product, through any of its public APIs (the C one included): a handful of small blocks
// per product that the allocator's per-thread cache serves, the same number every pass.
// The pass holds 11 products (4 forward, 4 dW, 3 dX).
long allocations_per_pass(Precision precision) {
  Net net(precision, 14);
  const Matrix<float> obs = random_float(48, 128, 12), g = random_float(5, 128, 13);
  const auto step = [&] {
    net.params.zero_grad();
    net.mlp.forward(obs);
    net.mlp.backward(g);
  };
  step();  // creates the primitives and sizes the buffers
  long first = 0;
  for (int pass = 0; pass < 3; ++pass) {
    test::AllocationCounter counter;
    step();
    if (pass == 0) first = counter.count();
    EXPECT_EQ(counter.count(), first) << precision_name(precision) << ": pass " << pass;
  }
  return first;
}

TEST(OnednnF32Mlp, TrainingPassesAllocateOnlyInsideOnednnAndAsMuchEachTime) {
  constexpr long kProducts = 11;
  EXPECT_EQ(allocations_per_pass(Precision::kF32), 0);
  EXPECT_LE(allocations_per_pass(Precision::kF32Onednn), 8 * kProducts);
  if (detected_cpu_features().bf16_usable()) {
    EXPECT_LE(allocations_per_pass(Precision::kBf16), 8 * kProducts);
  }
}

TEST(OnednnF32Precision, NamedAndAcceptedOnEveryCpu) {
  EXPECT_STREQ(precision_name(Precision::kF32Onednn), "f32_onednn");
  EXPECT_EQ(resolve_precision("f32_onednn", CpuFeatures{}), Precision::kF32Onednn);
}

}  // namespace
}  // namespace uavmarl::nn
