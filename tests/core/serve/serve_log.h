// What the serve command tests read of a `uavmarl serve` started in the background
// (tests/support/background_run.h): its log, and the port it printed once it was bound.
#pragma once

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace uavmarl::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The port of the "serving ... at http://127.0.0.1:PORT/" line, or 0 before it appears.
inline int bound_port(const std::string& log) {
  std::smatch m;
  static const std::regex line(R"(serving .* at http://127\.0\.0\.1:([0-9]+)/)");
  return std::regex_search(log, m, line) ? std::stoi(m[1]) : 0;
}

}  // namespace uavmarl::test
