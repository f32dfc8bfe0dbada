// Runs the real `uavmarl` binary, as a user would, and captures what it printed and its
// exit code: the command-line tests check messages and exit codes end to end.
#pragma once

#include "tests/support/scratch_dir.h"  // the scratch directory most command tests use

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

}  // namespace uavmarl::test
