// A stack of dense layers: RLlib's torch FullyConnectedNetwork body (`fcnet_hiddens`,
// `fcnet_activation`): each hidden size is a dense layer with the hidden activation, then
// an output layer, linear by default (logits or value). A shared trunk (ppo-large) is an
// Mlp whose output layer carries the hidden activation too, with Dense heads on top.
//
// Parameters are registered as PREFIX/<layer index>/weight and .../bias, layers numbered
// from 0 at the input. Only the first layer's input gradient is optional
// (needs_input_grad, off for a network fed by observations).
#pragma once

#include <string_view>
#include <vector>

#include "core/nn/activation.h"
#include "core/nn/dense.h"
#include "core/nn/parameter_set.h"
#include "core/nn/precision.h"
#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn {

struct MlpSpec {
  Index input_size = 0;
  std::vector<Index> hidden_sizes;  // e.g. {256, 256} or {512, 256, 128}; may be empty
  Index output_size = 0;
  Activation hidden_activation = Activation::kTanh;
  Activation output_activation = Activation::kIdentity;
  bool needs_input_grad = false;
  Precision precision = Precision::kF32;  // of the products (precision.h; float only)

  // RLlib's FC net as the algorithms use it: tanh hidden layers, linear output, no input
  // gradient (hidden sizes come from configuration keys as ints).
  static MlpSpec tanh_net(Index inputs, const std::vector<int>& hidden, Index outputs,
                          Precision precision = Precision::kF32) {
    MlpSpec spec;
    spec.precision = precision;
    spec.input_size = inputs;
    spec.hidden_sizes.assign(hidden.begin(), hidden.end());
    spec.output_size = outputs;
    return spec;
  }
};

template <class S>
class Mlp {
 public:
  Mlp(ParameterSet<S>& params, std::string_view prefix, const MlpSpec& spec);
  Mlp(Mlp&&) noexcept = default;
  Mlp& operator=(Mlp&&) noexcept = default;

  // Another network over the same parameters, with its own buffers (see Dense).
  Mlp share_parameters() const { return Mlp(*this); }

  Index input_size() const { return layers_.front().input_size(); }
  Index output_size() const { return layers_.back().output_size(); }
  std::size_t num_layers() const { return layers_.size(); }
  Dense<S>& layer(std::size_t i) { return layers_[i]; }
  const Dense<S>& layer(std::size_t i) const { return layers_[i]; }

  void resize_batch(Index batch);
  // INPUT: input_size x batch, alive and unchanged until backward().
  ConstMatrixMap<S> forward(const ConstMatrixRef<S>& input);
  // OUTPUT_GRAD: dL/d(output), output_size x batch; adds into the parameter gradients.
  void backward(const ConstMatrixRef<S>& output_grad);

  ConstMatrixMap<S> output() const { return layers_.back().output(); }
  // dL/d(input) of the last backward(); empty unless spec.needs_input_grad.
  ConstMatrixMap<S> input_grad() const { return layers_.front().input_grad(); }

  // RLlib's FC net: hidden layers normc(HIDDEN_STD), output layer normc(OUTPUT_STD),
  // biases zero; layers drawn in order from the input.
  void init_normc(Rng& rng, S hidden_std, S output_std);

 private:
  Mlp(const Mlp& other);

  std::vector<Dense<S>> layers_;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace uavmarl::nn
