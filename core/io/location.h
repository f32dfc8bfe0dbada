// A borrowed reference to an open file, group or dataset: what the free functions of
// core/io (groups, attributes, tables, arrays) act on, so each is written once for all
// three. It does not own the identifier; pass it by value, never store it.
#pragma once

#include <hdf5.h>

#include <concepts>

namespace uavmarl::h5 {

class Location {
 public:
  template <class Object>
  requires requires(const Object& object) {
    { object.id() } -> std::convertible_to<hid_t>;
  }
  Location(const Object& object) : id_(object.id()) {}  // NOLINT: implicit by design

  hid_t id() const { return id_; }

 private:
  hid_t id_;
};

}  // namespace uavmarl::h5
