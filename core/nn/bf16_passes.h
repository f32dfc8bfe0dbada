// The passes a bf16 dense layer (dense.h, Precision::kBf16) makes over its activations,
// fused so that each column is read and written once while it is in L1, where the
// unfused layer made a pass per step over the whole batch:
//   forward:  broadcast the bias, add W x onto it, apply the activation, round the output
//             to bf16 for the next layer's product (four passes);
//   backward: dz = dy act'(y), sum its rows into the bias gradient, round it to bf16 for
//             the two backward products (three passes, and dz written in fp32).
// Fused, the forward product writes W x over the output (set_product_bf16, no bias
// broadcast and no read of the old output) and one pass adds the bias, applies the
// activation and rounds; the backward's one pass leaves dz in bf16 only.
//
// Per element the arithmetic is the unfused layer's (Eigen's tanh and the same
// expressions), so the forward output and the rounded dz have its bits; the bias
// gradient sums the columns in order, one at a time, where Eigen's row sum added them in
// groups of four: the same sum up to fp32 rounding.
#pragma once

#include "core/nn/activation.h"
#include "core/nn/gemm.h"
#include "core/nn/tensor.h"

namespace uavmarl::nn {

// Y <- act(Y + BIAS) (the bias added to every column) and, when Y16 is not null, Y rounded
// to bf16 into *Y16 (resized to Y's shape).
void bias_activate_bf16(Activation activation, const ConstVectorRef<float>& bias,
                        MatrixRef<float> y, Bf16Matrix* y16);

// DZ16 <- bf16(DY act'(Y)), resized to DY's shape, and BIAS_GRAD += the row sums of
// DY act'(Y) in fp32. SCRATCH: two columns' worth of space, grown when too small.
void activation_backward_bf16(Activation activation, const ConstMatrixRef<float>& y,
                              const ConstMatrixRef<float>& dy, VectorRef<float> bias_grad,
                              Bf16Matrix& dz16, Vector<float>& scratch);

}  // namespace uavmarl::nn
