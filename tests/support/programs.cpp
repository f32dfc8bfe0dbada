#include "tests/support/programs.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string_view>

#include "tests/support/run_command.h"

namespace uavmarl::test {
namespace {

// "name=path|name=path|..." from tests/CMakeLists.txt; an empty path: not found.
const std::map<std::string, std::string>& configured_programs() {
  static const auto programs = [] {
    std::map<std::string, std::string> found;
    const std::string_view list = UAVMARL_TEST_PROGRAMS;
    std::size_t start = 0;
    while (start < list.size()) {
      std::size_t end = list.find('|', start);
      if (end == std::string_view::npos) end = list.size();
      const std::string_view entry = list.substr(start, end - start);
      const std::size_t equals = entry.find('=');
      if (equals != std::string_view::npos) {
        found[std::string(entry.substr(0, equals))] = std::string(entry.substr(equals + 1));
      }
      start = end + 1;
    }
    return found;
  }();
  return programs;
}

}  // namespace

std::string program(const std::string& name) {
  const auto& programs = configured_programs();
  const auto found = programs.find(name);
  if (found == programs.end()) {
    ADD_FAILURE() << name << " is not in UAVMARL_TEST_PROGRAMS (tests/CMakeLists.txt)";
    return "";
  }
  return found->second;
}

std::optional<std::string> missing_tools(std::initializer_list<const char*> programs,
                                         std::initializer_list<const char*> modules) {
  for (const char* name : programs) {
    if (program(name).empty()) return std::string(name) + " is not installed";
  }
  for (const char* module : modules) {
    const auto r = run_shell(program("python3") + " -c 'import " + module + "' 2>&1");
    if (r.exit_code != 0) return program("python3") + " cannot import " + module;
  }
  return std::nullopt;
}

bool tools_required() {
  const char* value = std::getenv("UAVMARL_REQUIRE_TOOLS");
  return value != nullptr && std::string_view(value) == "1";
}

}  // namespace uavmarl::test
