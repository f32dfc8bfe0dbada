// An open dataset, for the callers that attach attributes to a table or an array after
// writing it (units, descriptions) or inspect its shape.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/io/handle.h"
#include "core/io/location.h"

namespace uavmarl::h5 {

class Dataset {
 public:
  explicit Dataset(Handle handle) : handle_(std::move(handle)) {}
  hid_t id() const { return handle_.get(); }

  // The extent of each dimension; empty for a scalar dataset.
  std::vector<hsize_t> dims() const;
  // What reading it whole takes in memory (elements times the stored element size), and
  // what its data takes in the file (0 for a dataset declared but never written). A
  // reader of an untrusted file compares the two before it allocates.
  std::uint64_t declared_bytes() const;
  std::uint64_t stored_bytes() const;

 private:
  Handle handle_;
};

Dataset open_dataset(Location loc, std::string_view path);

// Creates PATH under LOC, with any missing intermediate groups; throws if it exists.
Dataset create_dataset(Location loc, std::string_view path, hid_t stored_type, hid_t space,
                       hid_t creation_plist);

}  // namespace uavmarl::h5
