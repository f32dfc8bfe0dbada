// Hidden-layer nonlinearities (RLlib's `fcnet_activation`: "tanh", "relu", "linear") and
// their backward passes. Both are written in terms of the layer OUTPUT y = act(z), so a
// dense layer applies them in place on its output buffer and keeps no pre-activation copy:
//   tanh: dz = dy (1 - y^2)        relu: dz = dy [y > 0] (0 at the kink, as torch)
#pragma once

#include <string_view>

#include "core/nn/tensor.h"

namespace uavmarl::nn {

enum class Activation { kIdentity, kTanh, kRelu };

// "linear" (RLlib's name for no activation; "identity" is accepted too), "tanh", "relu".
// Throws UsageError naming the valid ones.
Activation parse_activation(std::string_view name);
std::string_view activation_name(Activation activation);

// y <- act(y).
template <class S>
void activate(Activation activation, MatrixRef<S> y);

// grad_z <- grad_y * act'(z), from the output Y = act(z). GRAD_Z may alias GRAD_Y.
template <class S>
void activation_backward(Activation activation, const ConstMatrixRef<S>& y,
                         const ConstMatrixRef<S>& grad_y, MatrixRef<S> grad_z);

}  // namespace uavmarl::nn
