// The tests' one scratch directory: a fresh empty directory under the system temp
// directory, unique per process and instance (so ctest -j runs tests side by side),
// removed with everything in it by the destructor.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace uavmarl::test {

class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::string& path() const { return path_; }
  // The path of NAME in the directory.
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::filesystem::path operator/(const std::string& name) const {
    return std::filesystem::path(path_) / name;
  }
  // Writes BYTES to NAME in the directory and returns its path.
  std::string write(const std::string& name, std::string_view bytes) const;

 private:
  std::string path_;
};

}  // namespace uavmarl::test
