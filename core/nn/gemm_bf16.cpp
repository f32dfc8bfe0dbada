// The products of gemm.h that run on oneDNN's matmul: bf16 (brgemm kernels on AMX tiles,
// or avx512_core_bf16's dot products), and oneDNN's own fp32 products, which bench nn
// measures ours against.
//
// oneDNN computes dst(M x N) = src(M x K) weights(K x N), row-major by default. Our C is
// column-major, so C += op(A) op(B) is computed as its transpose, C^T += op(B)^T op(A)^T:
// a column-major m x n C with leading dimension ldc is exactly a row-major n x m dst with
// row stride ldc, and a contiguous column-major operand is a row-major matrix of its
// transpose; a transposed operand is described by swapped strides, never copied. The
// fp32 destination accumulates through the post-op sum (C = 1 C + product).
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include <oneapi/dnnl/dnnl.hpp>

#include "core/nn/gemm.h"

namespace uavmarl::nn {
namespace {

// fp32 -> bf16, round to nearest even; NaN stays a (quiet) NaN.
inline std::uint16_t to_bf16(float x) {
  std::uint32_t bits;
  __builtin_memcpy(&bits, &x, sizeof bits);
  if ((bits & 0x7fffffffu) > 0x7f800000u) return static_cast<std::uint16_t>((bits >> 16) | 0x40);
  bits += 0x7fffu + ((bits >> 16) & 1u);
  return static_cast<std::uint16_t>(bits >> 16);
}

// The same with avx512_bf16's vcvtneps2bf16 (every AMX CPU has it), chosen at run time:
// twice the portable loop's speed for a 512 x 256 weight matrix. Identical bits but for
// fp32 denormals, which the instruction flushes to zero.
__attribute__((target("avx512f,avx512bf16,avx512vl"))) void convert_avx512_bf16(
    const float* in, Index n, std::uint16_t* out) {
  Index i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m256bh v = _mm512_cvtneps_pbh(_mm512_loadu_ps(in + i));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i), reinterpret_cast<const __m256i&>(v));
  }
  for (; i < n; ++i) out[i] = to_bf16(in[i]);
}

using dnnl::memory;

// One primitive per product shape, with its memory objects, whose data handles are set
// per call, its scratchpad and its argument list for the C API's execute (the C++ one
// builds an unordered_map of the arguments on the heap at every call). oneDNN's execute
// still builds its own argument map and context inside, about 7 small heap blocks per
// product that no public API avoids; tests/core/nn/onednn_f32_test.cpp holds them to that.
struct Product {
  dnnl::matmul primitive;
  memory src, weights, dst, scratchpad;
  std::vector<unsigned char> scratchpad_storage;
  dnnl_exec_arg_t args[4];
};

// The operands' type (bf16, or f32 for oneDNN's fp32 products) and leading dimensions.
struct Operands {
  memory::data_type type;
  Index lda, ldb;
};

// m, n, k, ta, tb, ldc, accumulate, operand type, lda, ldb
using ShapeKey = std::tuple<Index, Index, Index, bool, bool, Index, bool, int, Index, Index>;

// Everything oneDNN needs on one thread. oneDNN 2.6 as Debian builds it threads with
// OpenMP: limiting this thread's OpenMP team to itself, before the first primitive is
// created, makes every product single-threaded, hence bit-reproducible whichever pool
// thread runs it.
class ThreadContext {
 public:
  ThreadContext() : engine_(engine()), stream_(engine_) {}

  static dnnl::engine& engine() {
    static dnnl::engine cpu(dnnl::engine::kind::cpu, 0);
    return cpu;
  }

  Product& product(Index m, Index n, Index k, bool ta, bool tb, Index ldc, bool accumulate,
                   const Operands& operands) {
    const ShapeKey key{
        m,           n, k, ta, tb, ldc, accumulate, static_cast<int>(operands.type), operands.lda,
        operands.ldb};
    auto found = products_.find(key);
    if (found != products_.end()) return *found->second;
    return *products_.emplace(key, create(m, n, k, ta, tb, ldc, accumulate, operands))
                .first->second;
  }

  dnnl::stream& stream() { return stream_; }

 private:
  std::unique_ptr<Product> create(Index m, Index n, Index k, bool ta, bool tb, Index ldc,
                                  bool accumulate, const Operands& operands) {
    using dt = memory::data_type;
    const Index lda = operands.lda, ldb = operands.ldb;
    // src = op(B)^T, n x k: B stored k x n (plain) is row-major n x k with row stride ldb;
    // B stored n x k (transposed) is its column-major form.
    const memory::desc src(memory::dims{n, k}, operands.type,
                           tb ? memory::dims{1, ldb} : memory::dims{ldb, 1});
    // weights = op(A)^T, k x m: A stored m x k (plain) is row-major k x m with row stride
    // lda; A stored k x m (transposed) is its column-major form.
    const memory::desc weights(memory::dims{k, m}, operands.type,
                               ta ? memory::dims{1, lda} : memory::dims{lda, 1});
    const memory::desc dst(memory::dims{n, m}, dt::f32, memory::dims{ldc, 1});
    dnnl::primitive_attr attr;
    if (accumulate) {
      dnnl::post_ops sum;
      sum.append_sum(1.0f);
      attr.set_post_ops(sum);
    }
    attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
    const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src, weights, dst), attr, engine_);
    auto p = std::make_unique<Product>();
    p->primitive = dnnl::matmul(pd);
    p->src = memory(src, engine_, DNNL_MEMORY_NONE);
    p->weights = memory(weights, engine_, DNNL_MEMORY_NONE);
    p->dst = memory(dst, engine_, DNNL_MEMORY_NONE);
    p->scratchpad_storage.resize(pd.scratchpad_desc().get_size() + 64);
    p->scratchpad = memory(pd.scratchpad_desc(), engine_, p->scratchpad_storage.data());
    p->args[0] = {DNNL_ARG_SRC, p->src.get()};
    p->args[1] = {DNNL_ARG_WEIGHTS, p->weights.get()};
    p->args[2] = {DNNL_ARG_DST, p->dst.get()};
    p->args[3] = {DNNL_ARG_SCRATCHPAD, p->scratchpad.get()};
    return p;
  }

  static int single_threaded() {
    omp_set_num_threads(1);
    return 1;
  }

  int threads_ = single_threaded();
  dnnl::engine engine_;
  dnnl::stream stream_;
  std::map<ShapeKey, std::unique_ptr<Product>> products_;
};

ThreadContext& thread_context() {
  thread_local ThreadContext context;
  return context;
}

}  // namespace

void convert_to_bf16_portable(const float* in, Index n, std::uint16_t* out) {
  for (Index i = 0; i < n; ++i) out[i] = to_bf16(in[i]);
}

void convert_to_bf16(const float* in, Index n, std::uint16_t* out) {
  static const bool vector = detected_cpu_features().avx512_bf16;
  if (vector) {
    convert_avx512_bf16(in, n, out);
  } else {
    convert_to_bf16_portable(in, n, out);
  }
}

void Bf16Matrix::resize(Index rows, Index cols) {
  rows_ = rows;
  cols_ = cols;
  const auto size = static_cast<size_t>(rows_ * cols_);
  if (storage_.size() < size) storage_.resize(size);
}

void Bf16Matrix::assign(const ConstMatrixRef<float>& x) {
  resize(x.rows(), x.cols());
  if (x.outerStride() == rows_) {
    convert_to_bf16(x.data(), rows_ * cols_, storage_.data());
    return;
  }
  for (Index j = 0; j < cols_; ++j)
    convert_to_bf16(x.data() + j * x.outerStride(), rows_, &storage_[j * rows_]);
}

void Bf16Matrix::assign_padded_rows(const ConstMatrixRef<float>& x, Index rows) {
  resize(rows, x.cols());
  for (Index j = 0; j < cols_; ++j) {
    std::uint16_t* column = &storage_[j * rows_];
    convert_to_bf16(x.data() + j * x.outerStride(), x.rows(), column);
    std::fill(column + x.rows(), column + rows_, std::uint16_t{0});
  }
}

void Bf16Matrix::assign_padded_cols(const ConstMatrixRef<float>& x, Index cols) {
  assign(x);
  resize(rows_, cols);
  std::fill(storage_.begin() + x.rows() * x.cols(), storage_.begin() + rows_ * cols_,
            std::uint16_t{0});
}

Matrix<float> Bf16Matrix::to_float() const {
  Matrix<float> x(rows_, cols_);
  for (Index i = 0; i < rows_ * cols_; ++i) {
    const std::uint32_t bits = static_cast<std::uint32_t>(storage_[i]) << 16;
    __builtin_memcpy(x.data() + i, &bits, sizeof bits);
  }
  return x;
}

namespace {

// C (+)= op(A) op(B) on oneDNN, A and B of OPERANDS' type at A_DATA and B_DATA.
void product_onednn(const void* a_data, const void* b_data, Index m, Index n, Index k, Op op_a,
                    Op op_b, MatrixRef<float> c, bool accumulate, const Operands& operands) {
  if (k == 0 && !accumulate) c.setZero();
  if (m == 0 || n == 0 || k == 0) return;
  ThreadContext& context = thread_context();
  Product& p = context.product(m, n, k, op_a == Op::kTransposed, op_b == Op::kTransposed,
                               c.outerStride(), accumulate, operands);
  p.src.set_data_handle(const_cast<void*>(b_data));
  p.weights.set_data_handle(const_cast<void*>(a_data));
  p.dst.set_data_handle(c.data());
  const dnnl_status_t status =
      dnnl_primitive_execute(p.primitive.get(), context.stream().get(), 4, p.args);
  if (status != dnnl_success) {
    throw std::runtime_error("oneDNN matmul failed (status " + std::to_string(status) + ")");
  }
}

void product_bf16(const Bf16View& a, Op op_a, const Bf16View& b, Op op_b, MatrixRef<float> c,
                  bool accumulate) {
  const auto [m, n, k] =
      product_shape(a.rows, a.cols, op_a, b.rows, b.cols, op_b, c.rows(), c.cols(), "bf16 product");
  product_onednn(a.data, b.data, m, n, k, op_a, op_b, c, accumulate,
                 {memory::data_type::bf16, a.rows, b.rows});
}

}  // namespace

void add_product_onednn_f32(const ConstMatrixRef<float>& a, Op op_a, const ConstMatrixRef<float>& b,
                            Op op_b, MatrixRef<float> c) {
  const auto [m, n, k] = product_shape(a.rows(), a.cols(), op_a, b.rows(), b.cols(), op_b, c.rows(),
                                       c.cols(), "oneDNN f32 product");
  product_onednn(a.data(), b.data(), m, n, k, op_a, op_b, c, true,
                 {memory::data_type::f32, a.outerStride(), b.outerStride()});
}

void add_product_bf16(const Bf16View& a, Op op_a, const Bf16View& b, Op op_b, MatrixRef<float> c) {
  product_bf16(a, op_a, b, op_b, c, true);
}

void set_product_bf16(const Bf16View& a, Op op_a, const Bf16View& b, Op op_b, MatrixRef<float> c) {
  product_bf16(a, op_a, b, op_b, c, false);
}

}  // namespace uavmarl::nn
