// The matrix products of every layer, C += op(A) op(B), without a heap allocation per
// call. Eigen's own `c.noalias() += a * b` allocates its packing buffers on the heap for
// each product larger than EIGEN_STACK_ALLOCATION_LIMIT (128 KiB), which is every hidden
// layer of a 512-256-128 network at batch 128; glibc then returns and refetches that
// memory around each call (brk, page faults: ~10% of a training pass). Here the same
// Eigen kernel (general_matrix_matrix_product, Goto blocking, with the block sizes Eigen
// would choose) runs on packing buffers kept per thread, which grow to the largest
// product the thread has seen and are then reused. Products with a single row or column
// go to Eigen's GEMV, which needs no buffers.
#pragma once

#include "core/nn/tensor.h"

namespace uavmarl::nn {

enum class Op { kPlain, kTransposed };

// C += op(A) * op(B); all three column-major with any leading dimension. C must not
// overlap A or B. Throws std::invalid_argument when the shapes do not agree.
template <class S>
void add_product(const ConstMatrixRef<S>& a, Op op_a, const ConstMatrixRef<S>& b, Op op_b,
                 MatrixRef<S> c);

}  // namespace uavmarl::nn
