// The matrix products of every layer, C += op(A) op(B), without a heap allocation per
// call. Eigen's own `c.noalias() += a * b` allocates its packing buffers on the heap for
// each product larger than EIGEN_STACK_ALLOCATION_LIMIT (128 KiB), which is every hidden
// layer of a 512-256-128 network at batch 128; glibc then returns and refetches that
// memory around each call (brk, page faults: ~10% of a training pass). Here the same
// Eigen kernel (general_matrix_matrix_product, Goto blocking, with the block sizes Eigen
// would choose) runs on packing buffers kept per thread, which grow to the largest
// product the thread has seen and are then reused. Products with a single row or column
// go to Eigen's GEMV, which needs no buffers.
//
// Mixed precision (precision.h): with Precision::kBf16 the operands are rounded to bf16
// (round to nearest even) and oneDNN's matmul multiplies them on the CPU's matrix unit
// (AMX), accumulating in fp32 into the fp32 C. A layer that uses the same operand in two
// products (the weights forward and backward, its input forward and in dW) converts it
// once into a Bf16Matrix and passes that. oneDNN runs single-threaded on the calling
// thread (the pools parallelise across products, not within one), so a product's bits
// do not depend on the thread count; its primitives are created once per shape and
// thread and reused.
#pragma once

#include <cstdint>
#include <vector>

#include "core/nn/precision.h"
#include "core/nn/tensor.h"

namespace uavmarl::nn {

enum class Op { kPlain, kTransposed };

// The m x n result and inner size k of op(A) op(B) for operands of these shapes; throws
// std::invalid_argument naming WHAT and the shapes when they do not agree with C's.
struct ProductShape {
  Index m = 0, n = 0, k = 0;
};
ProductShape product_shape(Index a_rows, Index a_cols, Op op_a, Index b_rows, Index b_cols, Op op_b,
                           Index c_rows, Index c_cols, const char* what);

// C += op(A) * op(B); all three column-major with any leading dimension. C must not
// overlap A or B. Throws std::invalid_argument when the shapes do not agree.
template <class S>
void add_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                 MatrixRef<S> c);

// The same in PRECISION; double products are always double. bf16 rounds both operands on
// every call: layers that reuse an operand convert it once (Bf16Matrix) instead.
// kF32Onednn runs oneDNN's fp32 matmul whatever the shape (layers choose by f32_kernel).
template <class S>
void add_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                 MatrixRef<S> c, Precision precision);

// fp32 -> bf16, round to nearest even, of N values: with avx512_bf16's vcvtneps2bf16
// where the CPU has it (detected at run time), else a portable loop. The two give the same
// bits but for fp32 denormals, which the instruction flushes to (signed) zero.
void convert_to_bf16(const float* in, Index n, std::uint16_t* out);
// The portable loop alone (tests compare the two).
void convert_to_bf16_portable(const float* in, Index n, std::uint16_t* out);

// A column-major, contiguous bf16 matrix that a product reads: a Bf16Matrix or its
// leading columns.
struct Bf16View {
  const std::uint16_t* data = nullptr;
  Index rows = 0;
  Index cols = 0;
};

// A column-major, contiguous bf16 copy of an fp32 matrix; grows to the largest size it
// has held and is then reused (no allocation in steady state).
class Bf16Matrix {
 public:
  void assign(const ConstMatrixRef<float>& x);
  // X below which each column continues with zeros to ROWS (>= X's rows) entries, or
  // followed by zero columns to COLS: a product's inner size padded (dense.cpp).
  void assign_padded_rows(const ConstMatrixRef<float>& x, Index rows);
  void assign_padded_cols(const ConstMatrixRef<float>& x, Index cols);
  // ROWS x COLS with undefined contents, for a pass that writes the values itself.
  void resize(Index rows, Index cols);
  Index rows() const { return rows_; }
  Index cols() const { return cols_; }
  const std::uint16_t* data() const { return storage_.data(); }
  std::uint16_t* data() { return storage_.data(); }
  // Back to fp32 (tests).
  Matrix<float> to_float() const;
  operator Bf16View() const { return {storage_.data(), rows_, cols_}; }
  // The first COLS columns, without a copy.
  Bf16View leading_columns(Index cols) const { return {storage_.data(), rows_, cols}; }

 private:
  std::vector<std::uint16_t> storage_;
  Index rows_ = 0;
  Index cols_ = 0;
};

// Batches of at most this many columns stay fp32 in a bf16 layer (Dense, Lstm): acting for
// 8 UAVs, and any batch where rounding W to bf16 costs more than bf16 saves (the timings:
// experiments/speed/fp32_max_batch.md).
constexpr Index kFp32MaxBatch = 16;

// Whether a layer of PRECISION multiplies a batch of COLUMNS columns in bf16.
constexpr bool bf16_batch(Precision precision, Index columns) {
  return precision == Precision::kBf16 && columns > kFp32MaxBatch;
}

// The fp32 kernel of a layer of PRECISION for a batch of COLUMNS columns: oneDNN's for a
// training batch of an f32_onednn layer, ours otherwise (acting batches, where our small-batch
// path has no set-up to amortise, and every other precision).
constexpr Precision f32_kernel(Precision precision, Index columns) {
  return precision == Precision::kF32Onednn && columns > kFp32MaxBatch ? Precision::kF32Onednn
                                                                       : Precision::kF32;
}

// C += op(A) op(B) with bf16 operands and fp32 accumulation, on a CPU with AMX or
// avx512_bf16 (precision.h: resolve_precision() refuses bf16 elsewhere).
void add_product_bf16(const Bf16View& a, Op op_a, const Bf16View& b, Op op_b, MatrixRef<float> c);
// C = op(A) op(B), the same product written over C (whose old values are not read, nor
// need to be set): a layer adds its bias in the pass over the output that follows.
void set_product_bf16(const Bf16View& a, Op op_a, const Bf16View& b, Op op_b, MatrixRef<float> c);

// C += op(A) op(B) in fp32 by oneDNN's matmul, single-threaded like the bf16 products: the
// library product that bench nn measures add_product<float> against.
void add_product_onednn_f32(const ConstMatrixRef<float>& a, Op op_a, const ConstMatrixRef<float>& b,
                            Op op_b, MatrixRef<float> c);

}  // namespace uavmarl::nn
