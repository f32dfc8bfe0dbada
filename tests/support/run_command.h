// Runs the real `uavmarl` binary, as a user would, and captures what it printed and its
// exit code: the command-line tests check messages and exit codes end to end.
#pragma once

#include <string>

namespace uavmarl::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs COMMAND with /bin/sh and captures its stdout (add 2>&1 for stderr) and exit code.
CommandResult run_shell(const std::string& command);

// `arguments` is appended to the binary's path as shell words; runs in `directory`.
CommandResult run_uavmarl(const std::string& arguments, const std::string& directory = ".");

// A fresh empty directory under the system temp dir, removed by the destructor.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  void write(const std::string& name, const std::string& content) const;

 private:
  std::string path_;
};

}  // namespace uavmarl::test
