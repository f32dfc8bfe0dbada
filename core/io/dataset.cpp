#include "core/io/dataset.h"

#include <cstdint>
#include <string>

#include "core/io/check.h"
#include "core/io/layout.h"

namespace uavmarl::h5 {

std::vector<hsize_t> Dataset::dims() const {
  const std::string name = object_name(id());
  Handle space = adopt(H5Dget_space(id()), H5Sclose, "get the dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw_hdf5_error("get the rank of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr),
        "get the dimensions of " + name);
  return dims;
}

std::uint64_t Dataset::declared_bytes() const {
  const std::string name = object_name(id());
  Handle type = adopt(H5Dget_type(id()), H5Tclose, "get the type of " + name);
  // A long double, so that a forged extent of 2^63 rows cannot wrap around to little.
  long double bytes = static_cast<long double>(H5Tget_size(type.get()));
  for (const hsize_t d : dims()) bytes *= static_cast<long double>(d);
  constexpr auto kMax = static_cast<long double>(UINT64_MAX);
  return bytes >= kMax ? UINT64_MAX : static_cast<std::uint64_t>(bytes);
}

std::uint64_t Dataset::stored_bytes() const { return H5Dget_storage_size(id()); }

Dataset open_dataset(Location loc, std::string_view path) {
  const std::string path_text(path);
  return Dataset(adopt(H5Dopen2(loc.id(), path_text.c_str(), H5P_DEFAULT), H5Dclose,
                       "open dataset " + child_name(loc.id(), path)));
}

Dataset create_dataset(Location loc, std::string_view path, hid_t stored_type, hid_t space,
                       hid_t creation_plist) {
  const std::string name = child_name(loc.id(), path);
  Handle links = make_link_plist(name);
  const std::string path_text(path);
  return Dataset(adopt(H5Dcreate2(loc.id(), path_text.c_str(), stored_type, space, links.get(),
                                  creation_plist, H5P_DEFAULT),
                       H5Dclose, "create dataset " + name));
}

}  // namespace uavmarl::h5
