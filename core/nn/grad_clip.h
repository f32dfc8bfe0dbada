// Gradient clipping by global norm, as torch.nn.utils.clip_grad_norm_ (RLlib's
// apply_grad_clipping with `grad_clip`): with norm the Euclidean norm of all gradients of
// the set taken together,
//   every gradient *= min(1, clip / (norm + 1e-6))
// The norm is accumulated in double over chunks summed in the tensor type; the factor is
// rounded to the tensor type.
#pragma once

#include "core/nn/parameter_set.h"

namespace uavmarl::nn {

inline constexpr double kClipNormEpsilon = 1e-6;

// sqrt(sum over all gradient entries of g^2).
template <class S>
double global_grad_norm(const ParameterSet<S>& params);

// Scales the gradients as above and returns the norm they had before.
template <class S>
double clip_by_global_norm(ParameterSet<S>& params, double clip);

}  // namespace uavmarl::nn
