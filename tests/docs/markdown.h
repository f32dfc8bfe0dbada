// Reading the repository's Markdown as the docs tests check it: a file's text, and its
// ``` fenced blocks with their fence line.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace uavmarl::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct FencedBlock {
  std::string fence;  // its opening line, "```sh"
  std::string text;   // its lines, each ending in a newline
};

// Every ``` fenced block of MARKDOWN, in order.
inline std::vector<FencedBlock> fenced_blocks(const std::string& markdown) {
  std::vector<FencedBlock> blocks;
  std::istringstream lines(markdown);
  std::string line;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (line.rfind("```", 0) == 0) {
      if (!inside) blocks.push_back({line, ""});
      inside = !inside;
    } else if (inside) {
      blocks.back().text += line + "\n";
    }
  }
  return blocks;
}

}  // namespace uavmarl::test
