// N-dimensional numeric arrays: trajectories (positions [T, N, 2] int16, actions [T, N]
// int8, rewards [T, N] float32) and checkpoint tensors (results/README.md). Reading is strict
// about the element type, so a checkpoint never resumes through a silent conversion.
#pragma once

#include <hdf5.h>

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/dataset.h"
#include "core/io/location.h"
#include "core/io/types.h"

namespace uavmarl::h5 {

template <Numeric T>
struct Array {
  std::vector<T> data;        // row-major (C order), as numpy reads it
  std::vector<hsize_t> dims;  // empty for a scalar
};

// Element count of DIMS (1 for a scalar); throws std::invalid_argument if it overflows.
std::size_t element_count(const std::vector<hsize_t>& dims);

// How an array is laid out on disk: trajectories compress well; network weights and
// optimizer moments hardly do, and a checkpoint is written every few seconds, so those are
// stored contiguous (gzip made a checkpoint of the paper's network take ~130 ms).
enum class ArrayLayout { kCompressed, kContiguous };

// Type-erased implementations behind the templates below.
void write_array_data(Location loc, std::string_view name, const void* data,
                      const std::vector<hsize_t>& dims, hid_t native_type, hid_t stored_type,
                      ArrayLayout layout = ArrayLayout::kCompressed);
// The dims of DATASET after checking its stored type matches NATIVE_TYPE (class, size, sign).
std::vector<hsize_t> checked_array_dims(const Dataset& dataset, hid_t native_type,
                                        std::string_view wanted);
void read_array_data(const Dataset& dataset, hid_t native_type, void* data);

// Creates dataset NAME (and missing parent groups) under LOC holding the product of DIMS
// values from DATA (which may be null when that product is 0). Compressed and chunked
// when non-empty (unless LAYOUT says contiguous); an empty DIMS writes a scalar.
template <Numeric T>
void write_array(Location loc, std::string_view name, const T* data,
                 const std::vector<hsize_t>& dims, ArrayLayout layout = ArrayLayout::kCompressed) {
  write_array_data(loc, name, data, dims, NumericType<T>::native(), NumericType<T>::stored(),
                   layout);
}

// As above; DATA's size must equal the product of DIMS.
template <Numeric T>
void write_array(Location loc, std::string_view name, std::span<const T> data,
                 const std::vector<hsize_t>& dims) {
  if (data.size() != element_count(dims)) {
    throw std::invalid_argument("array '" + std::string(name) + "' has " +
                                std::to_string(data.size()) + " values for its " +
                                std::to_string(element_count(dims)) + " elements");
  }
  write_array(loc, name, data.data(), dims);
}

template <Numeric T>
Array<T> read_array(Location loc, std::string_view name) {
  const Dataset dataset = open_dataset(loc, name);
  Array<T> array;
  array.dims = checked_array_dims(dataset, NumericType<T>::native(), NumericType<T>::kName);
  array.data.resize(element_count(array.dims));
  read_array_data(dataset, NumericType<T>::native(), array.data.data());
  return array;
}

}  // namespace uavmarl::h5
