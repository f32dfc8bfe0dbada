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

// One of the post-processing scripts, results/SCRIPT, with Debian's interpreter (which has
// h5py, pandas, matplotlib), in DIRECTORY, stderr with stdout; ENVIRONMENT ("NAME=value ...")
// goes before the command.
CommandResult run_results_script(const std::string& script, const std::string& arguments,
                                 const std::string& directory, const std::string& environment = "");

}  // namespace uavmarl::test
