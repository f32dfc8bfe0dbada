// A borrowed reference to an open file, group or dataset: what the free functions of
// core/io (groups, attributes, tables, arrays) act on, so each is written once for all
// three. It does not own the identifier; pass it by value, never store it.
//
// It holds the identifier as int64_t, what hid_t is since HDF5 1.10 (core/io/types.cpp
// checks), so that headers which only pass locations on, core/algorithm.h and so every
// plug-in, do not pull <hdf5.h> in.
#pragma once

#include <concepts>
#include <cstdint>

namespace uavmarl::h5 {

class Location {
 public:
  template <class Object>
  requires requires(const Object& object) {
    { object.id() } -> std::convertible_to<int64_t>;
  }
  Location(const Object& object) : id_(object.id()) {}  // NOLINT: implicit by design

  int64_t id() const { return id_; }

 private:
  int64_t id_;
};

}  // namespace uavmarl::h5
