// How many groups, datasets, named datatypes and attributes are open in a file: zero after
// a failed call shows its error path closed everything it opened (the RAII handles'
// promise). Counted while the file is open, since closing it closes them all.
#pragma once

#include <hdf5.h>

#include "core/io/file.h"

namespace uavmarl::h5::testing {

inline ssize_t open_objects(const File& file) {
  return H5Fget_obj_count(file.id(),
                          H5F_OBJ_GROUP | H5F_OBJ_DATASET | H5F_OBJ_DATATYPE | H5F_OBJ_ATTR);
}

}  // namespace uavmarl::h5::testing
