// A results file is never half-written and never overwritten silently (results/README.md): it
// is written as NAME.h5.partial and renamed to NAME.h5 only by commit(). Dropping it
// without commit removes the partial file; keep_partial() instead leaves it for --resume.
// An existing NAME.h5 is refused unless replacing was asked for (--overwrite), and even
// then it stays in place until the new file is complete.
#pragma once

#include <filesystem>

#include "core/io/file.h"

namespace uavmarl::h5 {

enum class ExistingFile { kRefuse, kReplace };

// FINAL_PATH.partial: where a result is written until it is complete.
std::filesystem::path partial_path_for(const std::filesystem::path& final_path);

// The checks every output file passes before anything is written (a file name; an existing
// file refused under kRefuse; its directory created and writable), for outputs that are not
// HDF5 (core/io/text_output.h). Returns FINAL_PATH.partial; throws UsageError naming the path.
std::filesystem::path prepare_output_path(const std::filesystem::path& final_path,
                                          ExistingFile existing);

// Renames the complete PARTIAL over FINAL_PATH; on failure removes PARTIAL and throws
// RunError naming both. Every atomic output (HDF5 or text) ends here.
void commit_partial(const std::filesystem::path& partial, const std::filesystem::path& final_path);

class AtomicOutputFile {
 public:
  // Creates FINAL_PATH's directories and FINAL_PATH.partial (truncating a stale one).
  // Throws UsageError naming the file if it exists and EXISTING is kRefuse, or naming the
  // directory if it cannot be created or written.
  AtomicOutputFile(std::filesystem::path final_path, ExistingFile existing);

  // Reopens FINAL_PATH.partial, left by an interrupted run, read-write to continue it.
  // Throws UsageError if there is none, or if FINAL_PATH exists and EXISTING is kRefuse.
  static AtomicOutputFile reopen_partial(std::filesystem::path final_path, ExistingFile existing);

  AtomicOutputFile(AtomicOutputFile&& other) noexcept;
  AtomicOutputFile& operator=(AtomicOutputFile&& other) noexcept;
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  // Without commit() or keep_partial(): closes and removes the partial file.
  ~AtomicOutputFile();

  // The file being written; usable until commit() or keep_partial().
  File& file() { return file_; }
  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& partial_path() const { return partial_path_; }

  // Closes the file and renames it to final_path(), replacing any file there. Throws
  // RunError if closing or renaming fails (the partial file is then removed).
  void commit();
  // Closes the file and leaves it as partial_path(), for an interrupted run.
  void keep_partial();

 private:
  AtomicOutputFile(std::filesystem::path final_path, File file);
  void discard() noexcept;

  std::filesystem::path final_path_;
  std::filesystem::path partial_path_;
  File file_;
  bool pending_ = false;  // the partial file is ours to remove
};

}  // namespace uavmarl::h5
