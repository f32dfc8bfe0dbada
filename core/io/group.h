// Groups organise a results file (/scenario, /train, /eval/trajectories/<episode>, see
// results/README.md); these are the operations the writers and readers need on them.
#pragma once

#include <hdf5.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/io/handle.h"
#include "core/io/location.h"

namespace uavmarl::h5 {

class Group {
 public:
  explicit Group(Handle handle) : handle_(std::move(handle)) {}
  hid_t id() const { return handle_.get(); }

 private:
  Handle handle_;
};

// Creates PATH under LOC with any missing intermediate groups; throws if PATH exists.
Group create_group(Location loc, std::string_view path);
Group open_group(Location loc, std::string_view path);
// Opens PATH, creating it (and its parents) if it does not exist.
Group require_group(Location loc, std::string_view path);

// Whether PATH (relative to LOC, or absolute) names an object; false, not a throw, when
// an intermediate component is missing or is not a group.
bool exists(Location loc, std::string_view path);

// Whether PATH exists and is a group (false for a dataset there: a damaged file).
bool names_group(Location loc, std::string_view path);

// The names of the links directly in GROUP, in name order.
std::vector<std::string> list_members(Location group);

}  // namespace uavmarl::h5
