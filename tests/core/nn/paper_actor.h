// The paper's actor (48 -> 512-256-128 tanh -> 5) in a given precision, initialised as the
// learners do: the network the precision tests compare kernels on.
#pragma once

#include <cstdint>

#include "core/nn/mlp.h"
#include "core/nn/parameter_set.h"
#include "core/nn/precision.h"
#include "core/random/rng.h"

namespace uavmarl::nn::testing {

struct PaperActor {
  ParameterSet<float> params;
  Mlp<float> mlp;
  PaperActor(Precision p, std::uint64_t seed)
      : mlp(params, "actor", MlpSpec::tanh_net(48, {512, 256, 128}, 5, p)) {
    Rng rng(seed);
    mlp.init_normc(rng, 1.0f, 0.01f);
  }
};

}  // namespace uavmarl::nn::testing
