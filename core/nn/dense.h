// A fully connected layer y = act(W x + b) on a batch of columns: RLlib's SlimFC (torch
// nn.Linear followed by the activation). W is out x in (torch's [out, in] layout, so a
// checkpoint row is one output unit), b has out entries.
//
// forward() keeps a view of its input for backward(): the input must stay alive and
// unchanged until then (it is the previous layer's output, or the caller's observation
// batch). backward() ADDS dL/dW and dL/db into the parameters' gradients (call
// ParameterSet::zero_grad() first, as torch's optimizer.zero_grad()) and, only when the
// layer was built with needs_input_grad, computes dL/dx: the first layer of a network
// skips that product.
//
// The output buffer starts as the broadcast bias, the product W x accumulates onto it
// (add_product, gemm.h: no allocation per call) and the activation is applied in place.
// Buffers are BatchMatrix: the first batch of a size allocates, every later one reuses.
//
// In Precision::kBf16 (precision.h; float layers only) the products of a training batch
// run in bf16 with fp32 accumulation: forward() rounds W and the input to bf16 once, and
// backward() reuses both (W^T G, G X^T) with the pre-activation gradient rounded once for
// its two products. The fp32 W stays the master copy. The passes over the activations are
// fused (bf16_passes.h): W x is written over the output, then one pass adds the bias,
// applies the activation and, for a layer with set_bf16_output, rounds the output to bf16
// for the next layer, which takes that copy (forward's INPUT_BF16) instead of rounding its
// input again; backward's one pass leaves the pre-activation gradient in bf16 only.
// Acting batches (at most kFp32MaxBatch columns) stay fp32: measured faster there
// (gemm.h).
#pragma once

#include <string_view>

#include "core/nn/activation.h"
#include "core/nn/gemm.h"
#include "core/nn/parameter_set.h"
#include "core/nn/precision.h"
#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn {

template <class S>
class Dense {
 public:
  // Registers NAME/weight (out x in) and NAME/bias (out x 1) in PARAMS, both zero.
  Dense(ParameterSet<S>& params, std::string_view name, Index input_size, Index output_size,
        Activation activation, bool needs_input_grad, Precision precision = Precision::kF32);
  Dense(Dense&&) noexcept = default;
  Dense& operator=(Dense&&) noexcept = default;

  // Another layer over the same parameters with buffers of its own (one per thread that
  // acts, or an acting copy beside the training one). Gradients accumulate into the same
  // tensors.
  Dense share_parameters() const { return Dense(*this); }

  Index input_size() const { return weight_->value.cols(); }
  Index output_size() const { return weight_->value.rows(); }
  Activation activation() const { return activation_; }
  bool needs_input_grad() const { return needs_input_grad_; }
  Precision precision() const { return precision_; }

  // Sizes the buffers for BATCH columns; forward() does this itself.
  void resize_batch(Index batch);

  // act(W x + b) for the columns of INPUT (input_size x batch). INPUT_BF16, when not null,
  // is INPUT rounded to bf16 (the previous layer's output_bf16()): a bf16 pass multiplies
  // it instead of rounding INPUT again. Like INPUT, it must stay unchanged until backward().
  ConstMatrixMap<S> forward(const ConstMatrixRef<S>& input, const Bf16Matrix* input_bf16 = nullptr);
  // OUTPUT_GRAD is dL/dy (output_size x batch) for the last forward().
  void backward(const ConstMatrixRef<S>& output_grad);

  ConstMatrixMap<S> output() const { return output_.view(); }
  // Whether a bf16 forward() also leaves its output rounded to bf16 (output_bf16()), for a
  // next layer of the same network. Off by default.
  void set_bf16_output(bool on) { bf16_output_ = on; }
  // The last forward()'s output in bf16, or null when that pass did not make one.
  const Bf16Matrix* output_bf16() const {
    return bf16_pass_ && bf16_output_ ? &output_bf16_ : nullptr;
  }
  // dL/dx of the last backward(); empty unless needs_input_grad.
  ConstMatrixMap<S> input_grad() const { return input_grad_.view(); }

  // normc(STD) weights (init.h), zero bias: RLlib's SlimFC with normc_initializer.
  void init_normc(Rng& rng, S std);
  // xavier_uniform weights, zero bias: RLlib's LSTM-wrapper heads.
  void init_xavier_uniform(Rng& rng);

  Parameter<S>& weight() { return *weight_; }
  Parameter<S>& bias() { return *bias_; }
  const Parameter<S>& weight() const { return *weight_; }
  const Parameter<S>& bias() const { return *bias_; }

 private:
  Dense(const Dense&) = default;
  ConstStridedMap<S> input() const;
  void accumulate_grads(const ConstMatrixRef<S>& pre_activation_grad);

  Parameter<S>* weight_;
  Parameter<S>* bias_;
  Activation activation_;
  bool needs_input_grad_;
  Precision precision_;
  bool bf16_pass_ = false;                    // the last forward() ran in bf16: backward() does too
  Precision f32_products_ = Precision::kF32;  // its fp32 kernel otherwise (gemm.h f32_kernel)
  bool bf16_output_ = false;
  Bf16Matrix weight_bf16_, input_bf16_, grad_bf16_, output_bf16_, padded_input_bf16_;
  const Bf16Matrix* input16_ = nullptr;  // what the bf16 pass multiplied: input_bf16_ or given
  Vector<S> bf16_scratch_;
  const S* input_data_ = nullptr;
  Index input_stride_ = 0;
  BatchMatrix<S> output_;
  BatchMatrix<S> pre_activation_grad_;
  BatchMatrix<S> input_grad_;
};

extern template class Dense<float>;
extern template class Dense<double>;

}  // namespace uavmarl::nn
