// Runs the real `uavmarl` binary, as a user would, and captures what it printed and its
// exit code: the command-line tests check messages and exit codes end to end.
#pragma once

#include "tests/support/scratch_dir.h"  // the scratch directory most command tests use

#include <regex>
#include <string>

namespace uavmarl::test {

// COMMAND with `--OPTION VALUE`: its written value replaced, or the option appended. The
// command line refuses an option given twice (cli/README.md), so a test that changes one
// setting of a shared command line replaces it.
inline std::string with_option(const std::string& command, const std::string& option,
                               const std::string& value) {
  const std::regex written(
      "( --" + std::regex_replace(option, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      ")(=| )('[^']*'|[^ ]+)");
  if (std::regex_search(command, written)) {
    return std::regex_replace(command, written, "$1 " + value,
                              std::regex_constants::format_first_only);
  }
  return command + " --" + option + " " + value;
}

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
