// The matrix vocabulary of core/nn. Everything is column-major with one sample per COLUMN
// (a batch is features x batch), so an observation batch the simulator writes row-major as
// batch x obs_dim is already an obs_dim x batch column-major matrix: wrap it in a
// ConstMatrixMap and feed it to a network without copying. Inputs are taken as
// Eigen::Ref<const Matrix>, which binds a Matrix, a Map or a block of columns without a
// copy; pass those, never an expression (an expression would be copied into a temporary
// that the layer cannot keep for backward()).
//
// BatchMatrix is the buffer every layer keeps per batch: it grows to the largest batch
// seen and never shrinks, so switching between an acting batch of 8 and a training batch
// of 128 reuses the same memory (README.md#layout).
#pragma once

// GCC 12 reports Eigen's AVX-512 packet code (-march=native) as maybe-uninitialized: a
// known false positive inside the intrinsics headers, silenced for them alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <string>

namespace uavmarl::nn {

using Index = Eigen::Index;

template <class S>
using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S>
using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using MatrixMap = Eigen::Map<Matrix<S>>;
template <class S>
using ConstMatrixMap = Eigen::Map<const Matrix<S>>;
template <class S>
using MatrixRef = Eigen::Ref<Matrix<S>>;
template <class S>
using ConstMatrixRef = Eigen::Ref<const Matrix<S>>;
template <class S>
using VectorRef = Eigen::Ref<Vector<S>>;
template <class S>
using ConstVectorRef = Eigen::Ref<const Vector<S>>;
// A column-major view with any leading dimension: what a layer keeps of its input.
template <class S>
using ConstStridedMap = Eigen::Map<const Matrix<S>, 0, Eigen::OuterStride<>>;

// "[512, 48]": for messages.
inline std::string shape_text(Index rows, Index cols) {
  std::string text = "[";  // appended, not "[" + ...: GCC 12 warns -Wrestrict on that
  text += std::to_string(rows);
  text += ", ";
  text += std::to_string(cols);
  text += "]";
  return text;
}

template <class S>
class BatchMatrix {
 public:
  BatchMatrix() = default;
  explicit BatchMatrix(Index rows) : rows_(rows) {}

  // Sets the number of columns in use; reallocates only past the largest seen so far.
  void resize(Index cols) {
    if (cols > storage_.cols()) storage_.resize(rows_, cols);
    cols_ = cols;
  }

  Index rows() const { return rows_; }
  Index cols() const { return cols_; }
  S* data() { return storage_.data(); }
  const S* data() const { return storage_.data(); }

  MatrixMap<S> view() { return MatrixMap<S>(storage_.data(), rows_, cols_); }
  ConstMatrixMap<S> view() const { return ConstMatrixMap<S>(storage_.data(), rows_, cols_); }
  // Columns [first, first + count) of the view.
  MatrixMap<S> columns(Index first, Index count) {
    return MatrixMap<S>(storage_.data() + first * rows_, rows_, count);
  }
  ConstMatrixMap<S> columns(Index first, Index count) const {
    return ConstMatrixMap<S>(storage_.data() + first * rows_, rows_, count);
  }

 private:
  Matrix<S> storage_;
  Index rows_ = 0;
  Index cols_ = 0;
};

}  // namespace uavmarl::nn
