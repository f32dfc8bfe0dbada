#include "core/io/check.h"

#include <mutex>
#include <vector>

#include "core/error.h"

namespace uavmarl::h5 {
namespace {

// H5Ewalk2 visits the innermost record first when walking upward: that is the one
// that says what really went wrong ("errno = 13, error message = 'Permission denied'").
herr_t keep_innermost(unsigned n, const H5E_error2_t* error, void* client_data) {
  if (n == 0 && error != nullptr && error->desc != nullptr) {
    auto* message = static_cast<std::string*>(client_data);
    *message = error->func_name != nullptr ? std::string(error->func_name) + ": " : "";
    *message += error->desc;
  }
  return 0;
}

std::string innermost_hdf5_message() {
  std::string message;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

// Calls an HDF5 "get name" function twice: once for the length, once for the text.
template <class GetName>
std::string read_name(GetName get_name) {
  const ssize_t length = get_name(nullptr, 0);
  if (length <= 0) return {};
  std::vector<char> buffer(static_cast<std::size_t>(length) + 1);
  if (get_name(buffer.data(), buffer.size()) < 0) return {};
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

std::string file_part(hid_t id) {
  std::string file =
      read_name([id](char* buffer, std::size_t size) { return H5Fget_name(id, buffer, size); });
  H5Eclear2(H5E_DEFAULT);
  return file.empty() ? "<unknown file>" : file;
}

std::string path_part(hid_t id) {
  std::string path =
      read_name([id](char* buffer, std::size_t size) { return H5Iget_name(id, buffer, size); });
  H5Eclear2(H5E_DEFAULT);
  return path.empty() ? "/" : path;
}

}  // namespace

void silence_hdf5_errors() {
  // A thread-safe HDF5 keeps one error stack per thread, each printing by default, so
  // every thread that opens files (the cells of a sweep) silences its own.
  thread_local bool silenced = false;
  if (silenced) return;
  silenced = true;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

void throw_hdf5_error(std::string_view what) {
  std::string message = "cannot " + std::string(what);
  const std::string detail = innermost_hdf5_message();
  if (!detail.empty()) message += " (HDF5: " + detail + ")";
  throw RunError(message);
}

std::string object_name(hid_t id) { return file_part(id) + ":" + path_part(id); }

std::string child_name(hid_t parent, std::string_view child) {
  if (!child.empty() && child.front() == '/') return file_part(parent) + ":" + std::string(child);
  std::string path = path_part(parent);
  if (path.back() != '/') path += '/';
  return file_part(parent) + ":" + path + std::string(child);
}

}  // namespace uavmarl::h5
