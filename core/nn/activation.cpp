#include "core/nn/activation.h"

#include <string>

#include "core/error.h"

namespace uavmarl::nn {

Activation parse_activation(std::string_view name) {
  if (name == "linear" || name == "identity") return Activation::kIdentity;
  if (name == "tanh") return Activation::kTanh;
  if (name == "relu") return Activation::kRelu;
  throw UsageError("unknown activation '" + std::string(name) +
                   "'; valid activations are linear, relu, tanh");
}

std::string_view activation_name(Activation activation) {
  switch (activation) {
    case Activation::kIdentity:
      return "linear";
    case Activation::kTanh:
      return "tanh";
    case Activation::kRelu:
      return "relu";
  }
  return "?";
}

template <class S>
void activate(Activation activation, MatrixRef<S> y) {
  switch (activation) {
    case Activation::kIdentity:
      return;
    case Activation::kTanh:
      y.array() = y.array().tanh();
      return;
    case Activation::kRelu:
      y.array() = y.array().max(S(0));
      return;
  }
}

template <class S>
void activation_backward(Activation activation, const ConstMatrixRef<S>& y,
                         const ConstMatrixRef<S>& grad_y, MatrixRef<S> grad_z) {
  switch (activation) {
    case Activation::kIdentity:
      grad_z = grad_y;
      return;
    case Activation::kTanh:
      grad_z.array() = grad_y.array() * (S(1) - y.array().square());
      return;
    case Activation::kRelu:
      grad_z.array() = (y.array() > S(0)).select(grad_y.array(), S(0));
      return;
  }
}

#define UAVMARL_NN_INSTANTIATE(S)                                            \
  template void activate<S>(Activation, MatrixRef<S>);                       \
  template void activation_backward<S>(Activation, const ConstMatrixRef<S>&, \
                                       const ConstMatrixRef<S>&, MatrixRef<S>);
UAVMARL_NN_INSTANTIATE(float)
UAVMARL_NN_INSTANTIATE(double)
#undef UAVMARL_NN_INSTANTIATE

}  // namespace uavmarl::nn
