#include "core/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "core/error.h"

namespace uavmarl::h5 {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

void check_existing(const fs::path& final_path, ExistingFile existing) {
  std::error_code error;
  const fs::file_status status = fs::status(final_path, error);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status)) {
    throw UsageError("output file " + quoted(final_path) + " exists and is not a regular file");
  }
  if (existing == ExistingFile::kRefuse) {
    throw UsageError("output file " + quoted(final_path) +
                     " already exists; pass --overwrite to replace it");
  }
}

void check_writable_directory(const fs::path& final_path) {
  const fs::path directory =
      final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory, error)) {
    const std::string reason = error ? error.message() : "it is not a directory";
    throw UsageError("cannot create output directory " + quoted(directory) + ": " + reason);
  }
  if (::access(directory.c_str(), W_OK | X_OK) != 0) {
    throw UsageError("cannot write to output directory " + quoted(directory) + ": " +
                     std::strerror(errno));
  }
}

// The checks every output file passes before anything is written; returns the partial path.
fs::path prepare_output(const fs::path& final_path, ExistingFile existing) {
  if (final_path.empty() || !final_path.has_filename()) {
    throw UsageError("output file " + quoted(final_path) + " is not a file name");
  }
  check_existing(final_path, existing);
  check_writable_directory(final_path);
  return partial_path_for(final_path);
}

}  // namespace

fs::path prepare_output_path(const fs::path& final_path, ExistingFile existing) {
  return prepare_output(final_path, existing);
}

void commit_partial(const fs::path& partial, const fs::path& final_path) {
  std::error_code error;
  fs::rename(partial, final_path, error);
  if (!error) return;
  std::error_code ignored;
  fs::remove(partial, ignored);
  throw RunError("cannot rename " + quoted(partial) + " to " + quoted(final_path) + ": " +
                 error.message());
}

fs::path partial_path_for(const fs::path& final_path) {
  fs::path partial = final_path;
  partial += ".partial";
  return partial;
}

AtomicOutputFile::AtomicOutputFile(fs::path final_path, File file)
    : final_path_(std::move(final_path)),
      partial_path_(partial_path_for(final_path_)),
      file_(std::move(file)),
      pending_(true) {}

AtomicOutputFile::AtomicOutputFile(fs::path final_path, ExistingFile existing)
    : AtomicOutputFile(final_path, File::create(prepare_output(final_path, existing))) {}

AtomicOutputFile AtomicOutputFile::reopen_partial(fs::path final_path, ExistingFile existing) {
  const fs::path partial = prepare_output(final_path, existing);
  std::error_code error;
  if (!fs::is_regular_file(partial, error)) {
    throw UsageError("cannot resume: " + quoted(partial) + " does not exist");
  }
  return AtomicOutputFile(std::move(final_path), File::open_read_write(partial));
}

AtomicOutputFile::AtomicOutputFile(AtomicOutputFile&& other) noexcept
    : final_path_(std::move(other.final_path_)),
      partial_path_(std::move(other.partial_path_)),
      file_(std::move(other.file_)),
      pending_(std::exchange(other.pending_, false)) {}

AtomicOutputFile& AtomicOutputFile::operator=(AtomicOutputFile&& other) noexcept {
  if (this != &other) {
    if (pending_) discard();
    final_path_ = std::move(other.final_path_);
    partial_path_ = std::move(other.partial_path_);
    file_ = std::move(other.file_);
    pending_ = std::exchange(other.pending_, false);
  }
  return *this;
}

AtomicOutputFile::~AtomicOutputFile() {
  if (pending_) discard();
}

void AtomicOutputFile::commit() {
  if (!pending_) throw std::logic_error("commit() of " + quoted(final_path_) + " after its end");
  try {
    file_.close();
  } catch (...) {
    discard();
    throw;
  }
  pending_ = false;  // commit_partial removes the partial file itself if it fails
  commit_partial(partial_path_, final_path_);
}

void AtomicOutputFile::keep_partial() {
  if (!pending_) return;
  pending_ = false;
  file_.close();
}

void AtomicOutputFile::discard() noexcept {
  pending_ = false;
  try {
    file_.close();
  } catch (...) {
    // The partial file goes either way; a failed close has nothing left to report to.
  }
  std::error_code ignored;
  fs::remove(partial_path_, ignored);
}

}  // namespace uavmarl::h5
