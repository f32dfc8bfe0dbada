// The trainable tensors of a policy, by name: what Adam steps, what global-norm clipping
// scales, what a checkpoint stores and what a learner broadcasts to its actors. Each entry
// is a value matrix and a gradient matrix of the same shape (a torch Parameter and its
// .grad). Layers are built against a set and keep pointers to their entries, which never
// move (each lives on the heap), so the set may be moved but not copied; an actor and a
// critic registered in one set share one optimizer and one clipping norm, as in RLlib's
// torch policies (one optimizer, one param group).
//
// Names are HDF5 paths relative to the checkpoint group ("actor/0/weight"): non-empty
// components separated by '/'.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/nn/tensor.h"

namespace uavmarl::nn {

template <class S>
struct Parameter {
  std::string name;
  Matrix<S> value;
  Matrix<S> grad;
};

template <class S>
class ParameterSet {
 public:
  ParameterSet() = default;
  ParameterSet(ParameterSet&&) noexcept = default;
  ParameterSet& operator=(ParameterSet&&) noexcept = default;
  ParameterSet(const ParameterSet&) = delete;
  ParameterSet& operator=(const ParameterSet&) = delete;

  // A new rows x cols tensor, value and gradient zero. Throws std::invalid_argument for a
  // malformed or duplicate name.
  Parameter<S>& add(std::string name, Index rows, Index cols);

  std::size_t size() const { return entries_.size(); }
  Parameter<S>& operator[](std::size_t i) { return *entries_[i]; }
  const Parameter<S>& operator[](std::size_t i) const { return *entries_[i]; }
  // Null when there is none.
  Parameter<S>* find(std::string_view name);
  const Parameter<S>* find(std::string_view name) const;

  // Total number of scalars over all values.
  Index num_scalars() const;
  void zero_grad();
  // Copies every value from OTHER, which must hold the same names with the same shapes
  // (target networks, weight broadcast); throws std::invalid_argument otherwise.
  void copy_values_from(const ParameterSet& other);

 private:
  std::vector<std::unique_ptr<Parameter<S>>> entries_;
};

extern template class ParameterSet<float>;
extern template class ParameterSet<double>;

}  // namespace uavmarl::nn
