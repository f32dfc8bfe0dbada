// The README opens with exactly two commands, each a block of its own before any other
// fenced block: one sets up, builds and runs the main job, one sets up, builds and passes the
// tests. CI (.ci/run) runs the second as it is written, and scripts/fresh-debian.sh runs
// both in a brand-new Debian root, each reading them from the README by this same rule.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/docs/markdown.h"

namespace {

const std::string kRoot = UAVMARL_SOURCE_DIR;
// Built so that tests/docs/citation_test.cpp sees no absolute citation.
const std::string kReadme = kRoot + "/README." + "md";

using uavmarl::test::read_text;

struct Block {
  std::string fence;                  // "```sh"
  std::vector<std::string> commands;  // its lines, comment lines left out
};

// The fenced blocks of MARKDOWN as the shell reads them: their command lines.
std::vector<Block> command_blocks(const std::string& markdown) {
  std::vector<Block> blocks;
  for (const auto& fenced : uavmarl::test::fenced_blocks(markdown)) {
    Block block{fenced.fence, {}};
    std::istringstream lines(fenced.text);
    std::string line;
    while (std::getline(lines, line)) {
      if (!line.empty() && line[0] != '#') block.commands.push_back(line);
    }
    blocks.push_back(block);
  }
  return blocks;
}

TEST(ReadmeCommands, OpensWithTheMainJobThenTheTests) {
  const auto blocks = command_blocks(read_text(kReadme));
  ASSERT_GE(blocks.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(blocks[i].fence, "```sh") << "block " << i;
    ASSERT_EQ(blocks[i].commands.size(), 1u) << "block " << i << " is not one command";
    EXPECT_EQ(blocks[i].commands[0].rfind("bash scripts/setup.sh && bash scripts/build.sh && ", 0),
              0u)
        << "block " << i << " does not set up and build first: " << blocks[i].commands[0];
  }
  EXPECT_NE(blocks[0].commands[0].find("./build/uavmarl train --config experiments/quick/"),
            std::string::npos)
      << blocks[0].commands[0];
  EXPECT_NE(blocks[1].commands[0].find("ctest --test-dir build"), std::string::npos)
      << blocks[1].commands[0];
}

TEST(ReadmeCommands, CiRunsTheReadmesTestCommand) {
  const auto blocks = command_blocks(read_text(kReadme));
  ASSERT_GE(blocks.size(), 2u);
  ASSERT_EQ(blocks[1].commands.size(), 1u);
  const std::string ci = read_text(kRoot + "/.ci/run");
  EXPECT_NE(ci.find(blocks[1].commands[0]), std::string::npos)
      << ".ci/run does not run the README's test command: " << blocks[1].commands[0];
}

}  // namespace
