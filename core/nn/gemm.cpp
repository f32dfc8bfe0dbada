#include "core/nn/gemm.h"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace uavmarl::nn {
namespace {

#if EIGEN_VERSION_AT_LEAST(3, 4, 0)
// Eigen's level-3 blocking interface over buffers that outlive the call.
template <class S>
class ReusedBlocking : public Eigen::internal::level3_blocking<S, S> {
 public:
  void prepare(Index m, Index n, Index k) {
    Index kc = k;
    Index mc = m;
    Index nc = n;
    Eigen::internal::computeProductBlockingSizes<S, S, 1, Index>(kc, mc, nc, Index(1));
    this->m_kc = kc;
    this->m_mc = mc;
    this->m_nc = nc;
    if (block_a_.size() < kc * mc) block_a_.resize(kc * mc);
    if (block_b_.size() < kc * nc) block_b_.resize(kc * nc);
    this->m_blockA = block_a_.data();
    this->m_blockB = block_b_.data();
  }

 private:
  Vector<S> block_a_;  // Eigen-aligned storage
  Vector<S> block_b_;
};

// One set of packing buffers per thread and scalar type, shared by every product.
template <class S>
ReusedBlocking<S>& thread_blocking() {
  thread_local ReusedBlocking<S> blocking;
  return blocking;
}

template <class S, int LhsOrder, int RhsOrder>
void run_gemm(const ConstMatrixRef<S>& a, const ConstMatrixRef<S>& b, MatrixRef<S> c, Index k) {
  ReusedBlocking<S>& blocking = thread_blocking<S>();
  blocking.prepare(c.rows(), c.cols(), k);
  Eigen::internal::general_matrix_matrix_product<Index, S, LhsOrder, false, S, RhsOrder, false,
                                                 Eigen::ColMajor, 1>::run(c.rows(), c.cols(), k,
                                                                          a.data(), a.outerStride(),
                                                                          b.data(), b.outerStride(),
                                                                          c.data(), 1,
                                                                          c.outerStride(), S(1),
                                                                          blocking, nullptr);
}
#endif

// Few columns (acting: one per agent): packing the weights, as GEMM does, would cost as
// much as the product. This kernel streams A once and keeps a block of C in registers:
// up to kPackets vectors of rows by kCols columns of accumulators.
#ifdef EIGEN_VECTORIZE_AVX512
constexpr int kPackets = 3;  // 24 accumulators of 32 registers
constexpr int kCols = 8;
#else
constexpr int kPackets = 2;  // 8 accumulators of 16 registers
constexpr int kCols = 4;
#endif
constexpr Index kSmallBatch = 16;

template <class S, int Packets, int Cols>
void small_batch_block(const S* a, Index lda, Index k, const S* b, Index ldb, S* c, Index ldc) {
  using Packet = typename Eigen::internal::packet_traits<S>::type;
  constexpr int kLanes = Eigen::internal::packet_traits<S>::size;
  Packet acc[Cols][Packets];
  for (int j = 0; j < Cols; ++j) {
    for (int p = 0; p < Packets; ++p) {
      acc[j][p] = Eigen::internal::ploadu<Packet>(c + j * ldc + p * kLanes);
    }
  }
  for (Index kk = 0; kk < k; ++kk) {
    Packet column[Packets];
    for (int p = 0; p < Packets; ++p) {
      column[p] = Eigen::internal::ploadu<Packet>(a + kk * lda + p * kLanes);
    }
    for (int j = 0; j < Cols; ++j) {
      const Packet scale = Eigen::internal::pset1<Packet>(b[j * ldb + kk]);
      for (int p = 0; p < Packets; ++p) {
        acc[j][p] = Eigen::internal::pmadd(column[p], scale, acc[j][p]);
      }
    }
  }
  for (int j = 0; j < Cols; ++j) {
    for (int p = 0; p < Packets; ++p) {
      Eigen::internal::pstoreu(c + j * ldc + p * kLanes, acc[j][p]);
    }
  }
}

// C += A B for COLS columns over the leading rows that fill whole packets: blocks of
// kPackets packets, then one block of fewer for the rest (256 rows = 5 x 48 + 16).
// Returns how many rows that was.
template <class S, int Cols>
Index small_batch_columns(const ConstMatrixRef<S>& a, const S* b, Index ldb, S* c, Index ldc) {
  constexpr Index kLanes = Eigen::internal::packet_traits<S>::size;
  const Index rows = a.rows();
  const Index lda = a.outerStride();
  const Index k = a.cols();
  Index r = 0;
  for (; r + kPackets * kLanes <= rows; r += kPackets * kLanes) {
    small_batch_block<S, kPackets, Cols>(a.data() + r, lda, k, b, ldb, c + r, ldc);
  }
  if constexpr (kPackets > 2) {
    if (r + 2 * kLanes <= rows) {
      small_batch_block<S, 2, Cols>(a.data() + r, lda, k, b, ldb, c + r, ldc);
      r += 2 * kLanes;
    }
  }
  if (r + kLanes <= rows) {
    small_batch_block<S, 1, Cols>(a.data() + r, lda, k, b, ldb, c + r, ldc);
    r += kLanes;
  }
  return r;
}

template <class S, int Cols = kCols>
Index small_batch_tail(int cols, const ConstMatrixRef<S>& a, const S* b, Index ldb, S* c,
                       Index ldc) {
  if constexpr (Cols > 0) {
    if (cols == Cols) return small_batch_columns<S, Cols>(a, b, ldb, c, ldc);
    return small_batch_tail<S, Cols - 1>(cols, a, b, ldb, c, ldc);
  }
  return 0;
}

// C += A B with A plain and C of at most kSmallBatch columns, for the leading rows that fill
// whole packets; returns how many rows that was.
template <class S>
Index small_batch_rows(const ConstMatrixRef<S>& a, const ConstMatrixRef<S>& b, MatrixRef<S> c) {
  Index rows = 0;
  Index col = 0;
  for (; col + kCols <= c.cols(); col += kCols) {
    rows = small_batch_columns<S, kCols>(a, b.data() + col * b.outerStride(), b.outerStride(),
                                         c.data() + col * c.outerStride(), c.outerStride());
  }
  if (col < c.cols()) {
    rows =
        small_batch_tail<S>(static_cast<int>(c.cols() - col), a, b.data() + col * b.outerStride(),
                            b.outerStride(), c.data() + col * c.outerStride(), c.outerStride());
  }
  return rows;
}

// The same product through Eigen's expression templates (GEMV for vectors).
template <class S>
void eigen_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                   MatrixRef<S> c) {
  const bool ta = op_a == Op::kTransposed;
  const bool tb = op_b == Op::kTransposed;
  if (!ta && !tb) c.noalias() += a * b;
  if (!ta && tb) c.noalias() += a * b.transpose();
  if (ta && !tb) c.noalias() += a.transpose() * b;
  if (ta && tb) c.noalias() += a.transpose() * b.transpose();
}

template <class S>
void general_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                     MatrixRef<S> c, Index k) {
#if EIGEN_VERSION_AT_LEAST(3, 4, 0)
  if (c.rows() > 1 && c.cols() > 1) {
    const bool ta = op_a == Op::kTransposed;
    const bool tb = op_b == Op::kTransposed;
    constexpr int kCol = Eigen::ColMajor;
    constexpr int kRow = Eigen::RowMajor;
    if (!ta && !tb) run_gemm<S, kCol, kCol>(a, b, c, k);
    if (!ta && tb) run_gemm<S, kCol, kRow>(a, b, c, k);
    if (ta && !tb) run_gemm<S, kRow, kCol>(a, b, c, k);
    if (ta && tb) run_gemm<S, kRow, kRow>(a, b, c, k);
    return;
  }
#endif
  eigen_product<S>(a, op_a, b, op_b, c);
}

}  // namespace

ProductShape product_shape(Index a_rows, Index a_cols, Op op_a, Index b_rows, Index b_cols, Op op_b,
                           Index c_rows, Index c_cols, const char* what) {
  const bool ta = op_a == Op::kTransposed;
  const bool tb = op_b == Op::kTransposed;
  const ProductShape shape{ta ? a_cols : a_rows, tb ? b_rows : b_cols, ta ? a_rows : a_cols};
  const Index kb = tb ? b_cols : b_rows;
  if (shape.k != kb || c_rows != shape.m || c_cols != shape.n) {
    throw std::invalid_argument(std::string(what) + " of " + shape_text(shape.m, shape.k) +
                                " and " + shape_text(kb, shape.n) + " into " +
                                shape_text(c_rows, c_cols));
  }
  return shape;
}

template <class S>
void add_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                 MatrixRef<S> c) {
  const bool ta = op_a == Op::kTransposed;
  const bool tb = op_b == Op::kTransposed;
  const auto [m, n, k] = product_shape(a.rows(), a.cols(), op_a, b.rows(), b.cols(), op_b, c.rows(),
                                       c.cols(), "product");
  if (m == 0 || n == 0 || k == 0) return;
  if (ta || tb || n > kSmallBatch) {
    general_product<S>(a, op_a, b, op_b, c, k);
    return;
  }
  const Index done = small_batch_rows<S>(a, b, c);
  if (done < m) {
    general_product<S>(a.bottomRows(m - done), op_a, b, op_b, c.bottomRows(m - done), k);
  }
}

template <class S>
void add_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                 MatrixRef<S> c, Precision precision) {
  if constexpr (std::is_same_v<S, float>) {
    if (precision == Precision::kBf16) {
      thread_local Bf16Matrix a16, b16;
      a16.assign(a);
      b16.assign(b);
      add_product_bf16(a16, op_a, b16, op_b, c);
      return;
    }
    if (precision == Precision::kF32Onednn) {
      add_product_onednn_f32(a, op_a, b, op_b, c);
      return;
    }
  }
  add_product<S>(a, op_a, b, op_b, c);
}

template void add_product<float>(const ConstMatrixRef<float>&, Op, const ConstMatrixRef<float>&, Op,
                                 MatrixRef<float>);
template void add_product<float>(const ConstMatrixRef<float>&, Op, const ConstMatrixRef<float>&, Op,
                                 MatrixRef<float>, Precision);
template void add_product<double>(const ConstMatrixRef<double>&, Op, const ConstMatrixRef<double>&,
                                  Op, MatrixRef<double>, Precision);
template void add_product<double>(const ConstMatrixRef<double>&, Op, const ConstMatrixRef<double>&,
                                  Op, MatrixRef<double>);

}  // namespace uavmarl::nn
