// Where HDF5 failures become uavmarl::RunError. Every C API call in core/io is checked
// through these, and every message names the file and the object (SWIFT's single_io.c
// habit): a user who reads "cannot write field 'kl' of results/x.h5:/train/curve" knows
// what failed without a debugger.
#pragma once

#include <hdf5.h>

#include <string>
#include <string_view>

#include "core/io/handle.h"

namespace uavmarl::h5 {

// Turns off HDF5's printing of its error stack to stderr; the stack's innermost message
// goes into the RunError instead. Idempotent; the File factories call it.
void silence_hdf5_errors();

// Throws RunError("cannot WHAT (HDF5: innermost message)") and clears the error stack.
[[noreturn]] void throw_hdf5_error(std::string_view what);

inline void check(herr_t status, std::string_view what) {
  if (status < 0) throw_hdf5_error(what);
}

// For the htri_t functions (H5Lexists, H5Aexists...): false, true, or a throw.
inline bool check_tri(htri_t status, std::string_view what) {
  if (status < 0) throw_hdf5_error(what);
  return status > 0;
}

// Wraps a new identifier, or throws if the call that made it failed.
inline Handle adopt(hid_t id, Handle::Closer close, std::string_view what) {
  if (id < 0) throw_hdf5_error(what);
  return Handle(id, close);
}

// "FILE:/path/of/object" for messages; never throws (it runs on error paths).
std::string object_name(hid_t id);

// "FILE:/path/of/parent/child": names an object that may not exist yet.
std::string child_name(hid_t parent, std::string_view child);

}  // namespace uavmarl::h5
