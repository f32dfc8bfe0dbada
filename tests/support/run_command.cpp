#include "tests/support/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace uavmarl::test {

CommandResult run_uavmarl(const std::string& arguments, const std::string& directory) {
  return run_shell("cd '" + directory + "' && '" + std::string(UAVMARL_BINARY) + "' " + arguments +
                   " 2>&1");
}

CommandResult run_results_script(const std::string& script, const std::string& arguments,
                                 const std::string& directory, const std::string& environment) {
  return run_shell("cd '" + directory + "' && " + environment + " /usr/bin/python3 '" +
                   std::string(UAVMARL_SOURCE_DIR) + "/results/" + script + "' " + arguments +
                   " 2>&1");
}

CommandResult run_shell(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace uavmarl::test
