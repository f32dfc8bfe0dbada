// An open HDF5 file. Results are written through AtomicOutputFile (atomic_file.h); this is
// the plain file underneath, also used to read results back and to reopen a partial file
// read-write when a run resumes.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string_view>

#include "core/io/handle.h"

namespace uavmarl::h5 {

class File {
 public:
  // Creates PATH, truncating an existing file.
  static File create(const std::filesystem::path& path);
  static File open_read_only(const std::filesystem::path& path);
  static File open_read_write(const std::filesystem::path& path);

  hid_t id() const { return handle_.get(); }
  const std::filesystem::path& path() const { return path_; }
  bool is_open() const { return handle_.valid(); }

  // Writes everything buffered to disk; the file stays consistent if the process dies next.
  void flush();
  // Flushes and closes, reporting failure. Objects still open in the file are closed
  // with it (strong close degree), so nothing keeps the file open behind a rename.
  void close();

 private:
  File(Handle handle, std::filesystem::path path);
  static File open(const std::filesystem::path& path, unsigned flags, std::string_view access);

  Handle handle_;
  std::filesystem::path path_;
};

}  // namespace uavmarl::h5
