#include "core/io/file.h"

#include <string>

#include "core/io/check.h"

namespace uavmarl::h5 {
namespace {

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// Strong close degree: closing the file closes every object still open in it, so a
// forgotten group handle can neither keep the file open nor leave data unflushed.
Handle file_access_plist(const std::filesystem::path& path) {
  Handle plist = adopt(H5Pcreate(H5P_FILE_ACCESS), H5Pclose,
                       "create file access properties for " + quoted(path));
  check(H5Pset_fclose_degree(plist.get(), H5F_CLOSE_STRONG),
        "set close degree for " + quoted(path));
  return plist;
}

}  // namespace

File::File(Handle handle, std::filesystem::path path)
    : handle_(std::move(handle)), path_(std::move(path)) {}

File File::open(const std::filesystem::path& path, unsigned flags, std::string_view access) {
  silence_hdf5_errors();
  Handle plist = file_access_plist(path);
  Handle file = adopt(H5Fopen(path.c_str(), flags, plist.get()), H5Fclose,
                      "open HDF5 file " + quoted(path) + " " + std::string(access));
  return File(std::move(file), path);
}

File File::create(const std::filesystem::path& path) {
  silence_hdf5_errors();
  Handle access = file_access_plist(path);
  Handle file = adopt(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                      "create HDF5 file " + quoted(path));
  return File(std::move(file), path);
}

File File::open_read_only(const std::filesystem::path& path) {
  return open(path, H5F_ACC_RDONLY, "for reading");
}

File File::open_read_write(const std::filesystem::path& path) {
  return open(path, H5F_ACC_RDWR, "for reading and writing");
}

void File::flush() {
  check(H5Fflush(handle_.get(), H5F_SCOPE_LOCAL), "flush HDF5 file " + quoted(path_));
}

void File::close() {
  if (!handle_.valid()) return;
  check(handle_.release(), "close HDF5 file " + quoted(path_));
}

}  // namespace uavmarl::h5
