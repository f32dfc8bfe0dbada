#include "core/nn/mlp.h"

#include <stdexcept>
#include <string>

namespace uavmarl::nn {

template <class S>
Mlp<S>::Mlp(ParameterSet<S>& params, std::string_view prefix, const MlpSpec& spec) {
  if (spec.input_size <= 0 || spec.output_size <= 0) {
    throw std::invalid_argument("mlp '" + std::string(prefix) + "' needs positive input and " +
                                "output sizes");
  }
  layers_.reserve(spec.hidden_sizes.size() + 1);
  Index in = spec.input_size;
  for (std::size_t i = 0; i <= spec.hidden_sizes.size(); ++i) {
    const bool last = i == spec.hidden_sizes.size();
    const Index out = last ? spec.output_size : spec.hidden_sizes[i];
    if (out <= 0) {
      throw std::invalid_argument("mlp '" + std::string(prefix) + "' has a hidden size " +
                                  std::to_string(out));
    }
    layers_.emplace_back(params, std::string(prefix) + "/" + std::to_string(i), in, out,
                         last ? spec.output_activation : spec.hidden_activation,
                         i > 0 || spec.needs_input_grad, spec.precision);
    layers_.back().set_bf16_output(!last);  // the next layer multiplies it in bf16
    in = out;
  }
}

template <class S>
Mlp<S>::Mlp(const Mlp& other) {
  layers_.reserve(other.layers_.size());
  for (const Dense<S>& layer : other.layers_) layers_.push_back(layer.share_parameters());
}

template <class S>
void Mlp<S>::resize_batch(Index batch) {
  for (Dense<S>& layer : layers_) layer.resize_batch(batch);
}

template <class S>
ConstMatrixMap<S> Mlp<S>::forward(const ConstMatrixRef<S>& input) {
  layers_.front().forward(input);
  for (std::size_t i = 1; i < layers_.size(); ++i) {
    layers_[i].forward(layers_[i - 1].output(), layers_[i - 1].output_bf16());
  }
  return output();
}

template <class S>
void Mlp<S>::backward(const ConstMatrixRef<S>& output_grad) {
  layers_.back().backward(output_grad);
  for (std::size_t i = layers_.size() - 1; i-- > 0;) {
    layers_[i].backward(layers_[i + 1].input_grad());
  }
}

template <class S>
void Mlp<S>::init_normc(Rng& rng, S hidden_std, S output_std) {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    layers_[i].init_normc(rng, i + 1 == layers_.size() ? output_std : hidden_std);
  }
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace uavmarl::nn
