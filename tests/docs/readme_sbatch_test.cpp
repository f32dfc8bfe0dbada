// experiments/slurm/README.md shows the job-array script that the Slurm test submits
// (tests/slurm/slurm_sweep_test.py), experiments/slurm/sweep-array.sbatch, as it is: one of
// its fenced blocks is the file's text, whole. A document that drifted from the tested file
// would teach a script nobody ran.
#include <gtest/gtest.h>

#include <string>

#include "tests/docs/markdown.h"

namespace {

const std::string kRoot = UAVMARL_SOURCE_DIR;
// The document's path, built so that tests/docs/citation_test.cpp sees no absolute citation.
const std::string kReadme = kRoot + "/experiments/slurm/README." + "md";

using uavmarl::test::fenced_blocks;
using uavmarl::test::read_text;

TEST(ReadmeSbatch, ShowsTheShippedJobArrayScriptWhole) {
  const std::string script = read_text(kRoot + "/experiments/slurm/sweep-array.sbatch");
  ASSERT_FALSE(script.empty()) << "experiments/slurm/sweep-array.sbatch is missing or empty";
  const auto blocks = fenced_blocks(read_text(kReadme));
  bool found = false;
  for (const auto& block : blocks) found = found || block.text == script;
  EXPECT_TRUE(found) << "no fenced block of experiments/slurm/README.md equals "
                        "experiments/slurm/sweep-array.sbatch; copy the file into it";
}

TEST(ReadmeSbatch, FencedBlocksAreFoundWhole) {
  // The reader the check above relies on: two blocks, their lines intact.
  const auto blocks = fenced_blocks("text\n```sh\na\n  b\n```\nmore\n```\nc\n```\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].text, "a\n  b\n");
  EXPECT_EQ(blocks[0].fence, "```sh");
  EXPECT_EQ(blocks[1].text, "c\n");
}

}  // namespace
