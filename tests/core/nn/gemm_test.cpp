#include "core/nn/gemm.h"

#include <gtest/gtest.h>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;

struct Shape {
  Index m, n, k;
};

// C0 + op(A) op(B) through add_product against a plain triple loop, for shapes that hit
// every path: GEMV (a single row or column), the small-batch kernel (n <= 16, with and
// without a row tail), and the blocked GEMM.
TEST(Gemm, AllTranspositionsMatchANaiveProduct) {
  const Shape shapes[] = {{1, 7, 5},    {9, 1, 4},     {5, 8, 128},  {48, 8, 48},  {50, 3, 17},
                          {100, 17, 9}, {256, 16, 64}, {64, 64, 64}, {130, 70, 33}};
  for (const Shape& s : shapes) {
    for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
      for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
        const MatrixD a = op_a == Op::kPlain ? testing::random_matrix(s.m, s.k, 1)
                                             : testing::random_matrix(s.k, s.m, 1);
        const MatrixD b = op_b == Op::kPlain ? testing::random_matrix(s.k, s.n, 2)
                                             : testing::random_matrix(s.n, s.k, 2);
        const MatrixD c0 = testing::random_matrix(s.m, s.n, 3);
        MatrixD want = c0;
        for (Index i = 0; i < s.m; ++i) {
          for (Index j = 0; j < s.n; ++j) {
            for (Index l = 0; l < s.k; ++l) {
              const double x = op_a == Op::kPlain ? a(i, l) : a(l, i);
              const double y = op_b == Op::kPlain ? b(l, j) : b(j, l);
              want(i, j) += x * y;
            }
          }
        }
        MatrixD c = c0;
        add_product<double>(a, op_a, b, op_b, c);
        EXPECT_LT((c - want).cwiseAbs().maxCoeff(), 1e-12)
            << s.m << "x" << s.n << "x" << s.k << " " << int(op_a) << int(op_b);
      }
    }
  }
}

TEST(Gemm, FloatSmallBatchMatchesDouble) {
  // Row counts that end in blocks of 3, 2 and 1 packets and a remainder; 1 to 16 columns.
  for (const Index m : {5, 16, 37, 128, 256, 532}) {
    for (const Index n : {1, 3, 8, 11, 16}) {
      const Matrix<float> a = testing::random_matrix(m, 48, 4).cast<float>();
      const Matrix<float> b = testing::random_matrix(48, n, 5).cast<float>();
      Matrix<float> c = Matrix<float>::Ones(m, n);
      add_product<float>(a, Op::kPlain, b, Op::kPlain, c);
      const MatrixD want = (a.cast<double>() * b.cast<double>()).array() + 1.0;
      EXPECT_LT((c.cast<double>() - want).cwiseAbs().maxCoeff(), 1e-4) << m << "x" << n;
    }
  }
}

TEST(Gemm, BlocksOfLargerMatricesAreOperands) {
  // Columns of a bigger matrix (an LSTM step, the first rows of a buffer) keep their stride.
  const MatrixD big = testing::random_matrix(20, 30, 6);
  const MatrixD x = testing::random_matrix(7, 5, 7);
  MatrixD c = MatrixD::Zero(12, 5);
  add_product<double>(big.block(3, 4, 12, 7), Op::kPlain, x, Op::kPlain, c);
  EXPECT_LT((c - big.block(3, 4, 12, 7) * x).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Gemm, MismatchedShapesAreRejected) {
  MatrixD c(3, 3);
  EXPECT_THROW(add_product<double>(MatrixD(3, 2), Op::kPlain, MatrixD(3, 3), Op::kPlain, c),
               std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::nn
