// Weight initialisers, drawn from uavmarl::Rng so a seeded run starts from the same
// network on every machine. Element order is row-major (torch's order for a [out, in]
// weight); the draws themselves are our own (Box-Muller), not torch's.
//
// normc (RLlib's torch normc_initializer, models/torch/misc.py):
//     tensor.data.normal_(0, 1)
//     tensor.data *= std / torch.sqrt(tensor.data.pow(2).sum(1, keepdim=True))
// On a torch Linear weight [out, in], sum(1) runs over the inputs: each ROW, i.e. each
// output unit's incoming weight vector, gets Euclidean norm `std`. Our Dense weight is
// also out x in, so normc normalises rows here too (RLlib's TF version normalises the
// columns of its [in, out] kernel: the same vectors). SlimFC sets biases to 0.
// RLlib's FC net uses normc(1.0) for hidden layers and normc(0.01) for the logits; its
// LSTM wrapper leaves nn.LSTM's default init (uniform_init below) and gives the heads
// xavier_uniform.
#pragma once

#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn {

// Standard normal draws by the Box-Muller transform, two per pair of uniforms.
class NormalSampler {
 public:
  explicit NormalSampler(Rng& rng) : rng_(rng) {}
  double next();

 private:
  Rng& rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Standard normal entries, filled in row-major order.
template <class S>
void fill_normal(Rng& rng, MatrixRef<S> values);

// RLlib's normc: normal entries, then each row scaled to norm STD.
template <class S>
void normc_init(Rng& rng, S std, MatrixRef<S> weight);

// Uniform in [-bound, bound), row-major order (torch's nn.LSTM / nn.Linear default with
// bound = 1 / sqrt(fan)).
template <class S>
void uniform_init(Rng& rng, S bound, MatrixRef<S> values);

// torch.nn.init.xavier_uniform_ (gain 1): U(-a, a), a = sqrt(6 / (fan_in + fan_out)) for an
// out x in weight.
template <class S>
void xavier_uniform_init(Rng& rng, MatrixRef<S> weight);

}  // namespace uavmarl::nn
