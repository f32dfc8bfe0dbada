#include "core/io/text_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "core/error.h"

namespace uavmarl::io {
namespace {

namespace fs = std::filesystem;

void write_whole(const fs::path& path, std::string_view text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw RunError("cannot create '" + path.string() + "': " + std::strerror(errno));
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    throw RunError("cannot write '" + path.string() +
                   "': " + std::strerror(written ? errno : write_errno));
  }
}

}  // namespace

void write_text_atomically(const fs::path& final_path, std::string_view text,
                           h5::ExistingFile existing) {
  const fs::path partial = h5::prepare_output_path(final_path, existing);
  std::error_code error;
  try {
    write_whole(partial, text);
  } catch (...) {
    fs::remove(partial, error);
    throw;
  }
  h5::commit_partial(partial, final_path);
}

}  // namespace uavmarl::io
