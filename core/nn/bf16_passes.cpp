#include "core/nn/bf16_passes.h"

namespace uavmarl::nn {

void bias_activate_bf16(Activation activation, const ConstVectorRef<float>& bias,
                        MatrixRef<float> y, Bf16Matrix* y16) {
  const Index rows = y.rows();
  if (y16 != nullptr) y16->resize(rows, y.cols());
  for (Index j = 0; j < y.cols(); ++j) {
    auto column = y.col(j).array();
    switch (activation) {
      case Activation::kIdentity:
        column += bias.array();
        break;
      case Activation::kTanh:
        column = (column + bias.array()).tanh();
        break;
      case Activation::kRelu:
        column = (column + bias.array()).max(0.0f);
        break;
    }
    if (y16 != nullptr) convert_to_bf16(y.col(j).data(), rows, y16->data() + j * rows);
  }
}

void activation_backward_bf16(Activation activation, const ConstMatrixRef<float>& y,
                              const ConstMatrixRef<float>& dy, VectorRef<float> bias_grad,
                              Bf16Matrix& dz16, Vector<float>& scratch) {
  const Index rows = dy.rows();
  dz16.resize(rows, dy.cols());
  if (scratch.size() < 2 * rows) scratch.resize(2 * rows);
  auto dz = scratch.head(rows).array();
  auto sum = scratch.segment(rows, rows).array();
  sum.setZero();
  for (Index j = 0; j < dy.cols(); ++j) {
    switch (activation) {
      case Activation::kIdentity:
        dz = dy.col(j).array();
        break;
      case Activation::kTanh:
        dz = dy.col(j).array() * (1.0f - y.col(j).array().square());
        break;
      case Activation::kRelu:
        dz = (y.col(j).array() > 0.0f).select(dy.col(j).array(), 0.0f);
        break;
    }
    sum += dz;
    convert_to_bf16(scratch.data(), rows, dz16.data() + j * rows);
  }
  bias_grad.array() += sum;
}

}  // namespace uavmarl::nn
