// Ownership of one HDF5 identifier (file, group, dataset, dataspace, datatype, property
// list, attribute). Every identifier core/io obtains is wrapped at once, so a throw on any
// later line closes it and nothing leaks (README.md#layout).
#pragma once

#include <hdf5.h>

#include <utility>

namespace uavmarl::h5 {

class Handle {
 public:
  // The H5?close function that matches the kind of identifier.
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  Handle(hid_t id, Closer close) noexcept : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      close_ = other.close_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }

  // Closes without reporting: for destructors and error paths.
  void reset() noexcept {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }

  // Closes and returns what the close function returned, for callers that must know
  // (closing a file is where its buffered data reach the disk).
  herr_t release() noexcept {
    herr_t status = 0;
    if (id_ >= 0 && close_ != nullptr) status = close_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

}  // namespace uavmarl::h5
