#include "core/io/array.h"

#include <limits>

#include "core/io/check.h"
#include "core/io/layout.h"

namespace uavmarl::h5 {
namespace {

Handle make_array_space(const std::vector<hsize_t>& dims, const std::string& label) {
  if (dims.empty()) {
    return adopt(H5Screate(H5S_SCALAR), H5Sclose, "create the dataspace of " + label);
  }
  return adopt(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
               "create the dataspace of " + label);
}

bool same_element_type(hid_t stored, hid_t native) {
  const H5T_class_t kind = H5Tget_class(stored);
  if (kind != H5Tget_class(native) || H5Tget_size(stored) != H5Tget_size(native)) return false;
  return kind != H5T_INTEGER || H5Tget_sign(stored) == H5Tget_sign(native);
}

}  // namespace

std::size_t element_count(const std::vector<hsize_t>& dims) {
  std::size_t count = 1;
  for (const hsize_t extent : dims) {
    if (extent != 0 && count > std::numeric_limits<std::size_t>::max() / extent) {
      throw std::invalid_argument("array dimensions overflow the address space");
    }
    count *= extent;
  }
  return count;
}

void write_array_data(Location loc, std::string_view name, const void* data,
                      const std::vector<hsize_t>& dims, hid_t native_type, hid_t stored_type,
                      ArrayLayout layout) {
  const std::string label = "array " + child_name(loc.id(), name);
  const std::size_t count = element_count(dims);
  if (count > 0 && data == nullptr) throw std::invalid_argument(label + " has no data");
  Handle space = make_array_space(dims, label);
  const bool chunked = count > 0 && !dims.empty() && layout == ArrayLayout::kCompressed;
  Handle creation = chunked
                        ? make_compressed_layout(
                              choose_chunk(dims, H5Tget_size(stored_type), kArrayChunkBytes), label)
                        : make_contiguous_layout(label);
  const Dataset dataset = create_dataset(loc, name, stored_type, space.get(), creation.get());
  if (count == 0) return;
  check(H5Dwrite(dataset.id(), native_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + label);
}

std::vector<hsize_t> checked_array_dims(const Dataset& dataset, hid_t native_type,
                                        std::string_view wanted) {
  const std::string label = "array " + object_name(dataset.id());
  Handle stored = adopt(H5Dget_type(dataset.id()), H5Tclose, "get the type of " + label);
  if (!same_element_type(stored.get(), native_type)) {
    throw_hdf5_error("read " + label + " as " + std::string(wanted) + ": it holds " +
                     type_name(stored.get()));
  }
  return dataset.dims();
}

void read_array_data(const Dataset& dataset, hid_t native_type, void* data) {
  const std::vector<hsize_t> dims = dataset.dims();
  if (element_count(dims) == 0) return;
  check(H5Dread(dataset.id(), native_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "read array " + object_name(dataset.id()));
}

}  // namespace uavmarl::h5
