#include "core/nn/dense.h"

#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/nn/bf16_passes.h"
#include "core/nn/gemm.h"
#include "core/nn/init.h"

namespace uavmarl::nn {
namespace {

void check_shape(const char* what, Index rows, Index cols, Index want_rows, Index want_cols) {
  if (rows != want_rows || cols != want_cols) {
    throw std::invalid_argument(std::string("dense ") + what + " is " + shape_text(rows, cols) +
                                ", expected " + shape_text(want_rows, want_cols));
  }
}

// oneDNN 2.6's AMX kernels want a product's inner size in multiples of 32 (one tile row
// of bf16 pairs): with the paper's 48 observations at N = 8 the first layer's forward
// product (512 units, batch 128) took 40.6 us, 57.3 us written over C, against 16.7 and
// 13.7 us with the input padded with zeros to 64 (one thread, same run; batch 256 with 54
// inputs: 83-114 us against 50-53 us). So a bf16 forward pads W's columns and the input's
// rows with zeros up to the next multiple; the zeros add nothing to the sums.
constexpr Index kBf16InnerAlign = 32;

Index padded_inner(Index size) {
  return (size + kBf16InnerAlign - 1) / kBf16InnerAlign * kBf16InnerAlign;
}

}  // namespace

template <class S>
Dense<S>::Dense(ParameterSet<S>& params, std::string_view name, Index input_size, Index output_size,
                Activation activation, bool needs_input_grad, Precision precision)
    : weight_(&params.add(std::string(name) + "/weight", output_size, input_size)),
      bias_(&params.add(std::string(name) + "/bias", output_size, 1)),
      activation_(activation),
      needs_input_grad_(needs_input_grad),
      precision_(std::is_same_v<S, float> ? precision : Precision::kF32),
      output_(output_size),
      pre_activation_grad_(activation == Activation::kIdentity ? 0 : output_size),
      input_grad_(needs_input_grad ? input_size : 0) {}

template <class S>
void Dense<S>::resize_batch(Index batch) {
  output_.resize(batch);
  pre_activation_grad_.resize(batch);
  input_grad_.resize(needs_input_grad_ ? batch : 0);
}

template <class S>
ConstStridedMap<S> Dense<S>::input() const {
  return ConstStridedMap<S>(input_data_, input_size(), output_.cols(),
                            Eigen::OuterStride<>(input_stride_));
}

template <class S>
ConstMatrixMap<S> Dense<S>::forward(const ConstMatrixRef<S>& input, const Bf16Matrix* input_bf16) {
  if (input.rows() != input_size()) {
    check_shape("input", input.rows(), input.cols(), input_size(), input.cols());
  }
  resize_batch(input.cols());
  input_data_ = input.data();
  input_stride_ = input.outerStride();
  MatrixMap<S> y = output_.view();
  bf16_pass_ = bf16_batch(precision_, input.cols());
  f32_products_ = f32_kernel(precision_, input.cols());
  if constexpr (std::is_same_v<S, float>) {
    if (bf16_pass_) {
      if (input_bf16 != nullptr) {
        check_shape("bf16 input", input_bf16->rows(), input_bf16->cols(), input.rows(),
                    input.cols());
        input16_ = input_bf16;
      } else {
        input_bf16_.assign(input);
        input16_ = &input_bf16_;
      }
      const Index inner = padded_inner(input_size());
      if (inner == input_size()) {
        weight_bf16_.assign(weight_->value);
        set_product_bf16(weight_bf16_, Op::kPlain, *input16_, Op::kPlain, y);
      } else {  // backward's products take the unpadded input and W's leading columns
        weight_bf16_.assign_padded_cols(weight_->value, inner);
        padded_input_bf16_.assign_padded_rows(input, inner);
        set_product_bf16(weight_bf16_, Op::kPlain, padded_input_bf16_, Op::kPlain, y);
      }
      bias_activate_bf16(activation_, bias_->value.col(0), y,
                         bf16_output_ ? &output_bf16_ : nullptr);
      return output();
    }
  }
  y.colwise() = bias_->value.col(0);  // the product accumulates onto the bias
  add_product<S>(weight_->value, Op::kPlain, input, Op::kPlain, y, f32_products_);
  activate<S>(activation_, y);
  return output();
}

template <class S>
void Dense<S>::backward(const ConstMatrixRef<S>& output_grad) {
  check_shape("output gradient", output_grad.rows(), output_grad.cols(), output_size(),
              output_.cols());
  if constexpr (std::is_same_v<S, float>) {
    if (bf16_pass_ && activation_ != Activation::kIdentity) {
      // dz in bf16 and the bias gradient from one pass over the output gradient.
      activation_backward_bf16(activation_, output_.view(), output_grad, bias_->grad.col(0),
                               grad_bf16_, bf16_scratch_);
      add_product_bf16(grad_bf16_, Op::kPlain, *input16_, Op::kTransposed, weight_->grad);
      if (needs_input_grad_) {
        set_product_bf16(weight_bf16_.leading_columns(input_size()), Op::kTransposed, grad_bf16_,
                         Op::kPlain, input_grad_.view());
      }
      return;
    }
  }
  if (activation_ == Activation::kIdentity) {
    accumulate_grads(output_grad);
    return;
  }
  MatrixMap<S> grad_z = pre_activation_grad_.view();
  activation_backward<S>(activation_, output_.view(), output_grad, grad_z);
  accumulate_grads(grad_z);
}

template <class S>
void Dense<S>::accumulate_grads(const ConstMatrixRef<S>& grad_z) {
  if constexpr (std::is_same_v<S, float>) {
    if (bf16_pass_) {
      grad_bf16_.assign(grad_z);
      add_product_bf16(grad_bf16_, Op::kPlain, *input16_, Op::kTransposed, weight_->grad);
      bias_->grad.noalias() += grad_z.rowwise().sum();
      if (!needs_input_grad_) return;
      set_product_bf16(weight_bf16_.leading_columns(input_size()), Op::kTransposed, grad_bf16_,
                       Op::kPlain, input_grad_.view());
      return;
    }
  }
  add_product<S>(grad_z, Op::kPlain, input(), Op::kTransposed, weight_->grad, f32_products_);
  bias_->grad.noalias() += grad_z.rowwise().sum();
  if (!needs_input_grad_) return;
  MatrixMap<S> grad_x = input_grad_.view();
  grad_x.setZero();
  add_product<S>(weight_->value, Op::kTransposed, grad_z, Op::kPlain, grad_x, f32_products_);
}

template <class S>
void Dense<S>::init_normc(Rng& rng, S std) {
  normc_init<S>(rng, std, weight_->value);
  bias_->value.setZero();
}

template <class S>
void Dense<S>::init_xavier_uniform(Rng& rng) {
  xavier_uniform_init<S>(rng, weight_->value);
  bias_->value.setZero();
}

template class Dense<float>;
template class Dense<double>;

}  // namespace uavmarl::nn
