// Checkpoints of networks and of their optimizer in HDF5 (results/README.md, /train/checkpoint):
// one dataset per tensor, named as in the ParameterSet ("actor/0/weight" becomes nested
// groups), of the set's element type (float32 or float64), shape [rows, cols] stored
// row-major, so h5py reads f["actor/0/weight"][:] as torch's [out, in] weight; biases are
// [out, 1]. Values round-trip bit for bit.
//
// Adam's state goes to its own group: attribute `step` (int64), then exp_avg/<name> and
// exp_avg_sq/<name> (torch's state-dict names).
//
// Saving into a group that already holds a tensor of the same shape overwrites it in place
// (a run checkpoints into the same group each time). Loading first checks that every
// tensor of the set is in the group with the set's shape, and only then copies: a
// checkpoint from another network shape or fleet size throws UsageError naming the tensor,
// the expected and the found shape, and leaves the set untouched; so does a tensor that
// holds NaN or an infinity (damage: no run writes one). A tensor stored with
// another element type is a RunError from core/io (checkpoints never convert silently).
#pragma once

#include "core/io/location.h"
#include "core/nn/adam.h"
#include "core/nn/parameter_set.h"

namespace uavmarl::nn {

template <class S>
void save_parameters(h5::Location group, const ParameterSet<S>& params);
template <class S>
void load_parameters(h5::Location group, ParameterSet<S>& params);

template <class S>
void save_adam_state(h5::Location group, const Adam<S>& adam);
// Adam's parameters give the names and shapes to expect.
template <class S>
void load_adam_state(h5::Location group, Adam<S>& adam);

}  // namespace uavmarl::nn
