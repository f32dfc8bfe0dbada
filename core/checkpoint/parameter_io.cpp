#include "core/checkpoint/parameter_io.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/check.h"
#include "core/io/dataset.h"
#include "core/io/group.h"
#include "core/io/types.h"

namespace uavmarl::nn {
namespace {

template <class S>
using RowMajorMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(dims[i]);
  }
  return text + "]";
}

template <class S>
std::vector<hsize_t> dims_of(const Matrix<S>& m) {
  return {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
}

// Writes M as NAME under GROUP, replacing a dataset of the same shape already there.
template <class S>
void write_tensor(h5::Location group, const std::string& name, const Matrix<S>& m) {
  const RowMajorMatrix<S> row_major = m;
  const std::vector<hsize_t> dims = dims_of(m);
  if (!h5::exists(group, name)) {
    h5::write_array<S>(group, name, row_major.data(), dims, h5::ArrayLayout::kContiguous);
    return;
  }
  const h5::Dataset dataset = h5::open_dataset(group, name);
  const std::string label = h5::object_name(dataset.id());
  if (dataset.dims() != dims) {
    throw UsageError("cannot overwrite checkpoint tensor " + label + " of shape " +
                     dims_text(dataset.dims()) + " with shape " + dims_text(dims));
  }
  h5::checked_array_dims(dataset, h5::NumericType<S>::native(), h5::NumericType<S>::kName);
  h5::check(H5Dwrite(dataset.id(), h5::NumericType<S>::native(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     row_major.data()),
            "overwrite checkpoint tensor " + label);
}

// A NaN or infinite weight, moment or optimizer state is damage, never a value a run
// wrote: a policy with NaN weights acts without a word (and delivers nothing), and a
// resumed run would train on garbage.
template <class S>
void refuse_non_finite(const std::vector<S>& values, const std::string& label) {
  const auto bad =
      std::find_if(values.begin(), values.end(), [](S v) { return !std::isfinite(v); });
  if (bad == values.end()) return;
  throw UsageError("checkpoint tensor " + label + " holds " +
                   (std::isnan(*bad) ? "NaN" : "an infinity") + " (element " +
                   std::to_string(bad - values.begin()) + "); the checkpoint is damaged");
}

// Reads NAME under GROUP after checking it exists with SHAPE's shape and finite values.
template <class S>
RowMajorMatrix<S> read_tensor(h5::Location group, const std::string& name, const Matrix<S>& shape) {
  const std::vector<hsize_t> want = dims_of(shape);
  if (!h5::exists(group, name)) {
    throw UsageError("checkpoint " + h5::object_name(group.id()) + " has no tensor '" + name +
                     "' (expected shape " + dims_text(want) + ")");
  }
  const std::vector<hsize_t> found = h5::open_dataset(group, name).dims();
  if (found != want) {
    throw UsageError("checkpoint tensor '" + name + "' in " + h5::object_name(group.id()) +
                     " has shape " + dims_text(found) + ", expected " + dims_text(want) +
                     " (a checkpoint of another network shape?)");
  }
  h5::Array<S> array = h5::read_array<S>(group, name);
  refuse_non_finite<S>(array.data, h5::child_name(group.id(), name));
  return Eigen::Map<const RowMajorMatrix<S>>(array.data.data(), shape.rows(), shape.cols());
}

std::string joined(std::string_view prefix, const std::string& name) {
  return std::string(prefix) + "/" + name;
}

}  // namespace

template <class S>
void save_parameters(h5::Location group, const ParameterSet<S>& params) {
  for (std::size_t i = 0; i < params.size(); ++i) {
    write_tensor<S>(group, params[i].name, params[i].value);
  }
}

template <class S>
void load_parameters(h5::Location group, ParameterSet<S>& params) {
  std::vector<RowMajorMatrix<S>> values;
  values.reserve(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    values.push_back(read_tensor<S>(group, params[i].name, params[i].value));
  }
  for (std::size_t i = 0; i < params.size(); ++i) params[i].value = values[i];
}

template <class S>
void save_adam_state(h5::Location group, const Adam<S>& adam) {
  h5::write_int_attr(group, "step", adam.step_count());
  for (std::size_t i = 0; i < adam.size(); ++i) {
    const std::string& name = adam.parameter(i).name;
    write_tensor<S>(group, joined("exp_avg", name), adam.exp_avg(i));
    write_tensor<S>(group, joined("exp_avg_sq", name), adam.exp_avg_sq(i));
  }
}

template <class S>
void load_adam_state(h5::Location group, Adam<S>& adam) {
  if (!h5::has_attr(group, "step")) {
    throw UsageError("checkpoint " + h5::object_name(group.id()) +
                     " has no Adam state (attribute 'step')");
  }
  const std::int64_t step = h5::read_int_attr(group, "step");
  std::vector<RowMajorMatrix<S>> first;
  std::vector<RowMajorMatrix<S>> second;
  for (std::size_t i = 0; i < adam.size(); ++i) {
    const std::string& name = adam.parameter(i).name;
    first.push_back(read_tensor<S>(group, joined("exp_avg", name), adam.exp_avg(i)));
    second.push_back(read_tensor<S>(group, joined("exp_avg_sq", name), adam.exp_avg_sq(i)));
  }
  for (std::size_t i = 0; i < adam.size(); ++i) {
    adam.exp_avg(i) = first[i];
    adam.exp_avg_sq(i) = second[i];
  }
  adam.set_step_count(step);
}

#define UAVMARL_NN_INSTANTIATE(S)                                         \
  template void save_parameters<S>(h5::Location, const ParameterSet<S>&); \
  template void load_parameters<S>(h5::Location, ParameterSet<S>&);       \
  template void save_adam_state<S>(h5::Location, const Adam<S>&);         \
  template void load_adam_state<S>(h5::Location, Adam<S>&);
UAVMARL_NN_INSTANTIATE(float)
UAVMARL_NN_INSTANTIATE(double)
#undef UAVMARL_NN_INSTANTIATE

}  // namespace uavmarl::nn
