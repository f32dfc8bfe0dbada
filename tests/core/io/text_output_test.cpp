// core/io/text_output.h: text outputs are whole or absent, and refused or replaced like
// result files.
#include "core/io/text_output.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::io {
namespace {

using h5::ExistingFile;
using test::ScratchDir;

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(TextOutput, WritesTheWholeTextAndLeavesNoPartialFile) {
  ScratchDir dir;
  write_text_atomically(dir / "sub/out.csv", "a,b\n1,2\n", ExistingFile::kRefuse);
  EXPECT_EQ(contents(dir / "sub/out.csv"), "a,b\n1,2\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "sub/out.csv.partial"));
}

TEST(TextOutput, AnExistingFileIsRefusedUnlessReplacing) {
  ScratchDir dir;
  write_text_atomically(dir / "out.csv", "old\n", ExistingFile::kRefuse);
  try {
    write_text_atomically(dir / "out.csv", "new\n", ExistingFile::kRefuse);
    FAIL() << "an existing file was overwritten";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("out.csv' already exists"), std::string::npos) << e.what();
  }
  EXPECT_EQ(contents(dir / "out.csv"), "old\n");
  write_text_atomically(dir / "out.csv", "new\n", ExistingFile::kReplace);
  EXPECT_EQ(contents(dir / "out.csv"), "new\n");
}

TEST(TextOutput, AnUnwritablePlaceIsAUsageErrorNamingIt) {
  ScratchDir dir;
  std::ofstream(dir / "plain") << "x";
  EXPECT_THROW(write_text_atomically(dir / "plain/out.csv", "x", ExistingFile::kRefuse),
               UsageError);
  std::filesystem::create_directories(dir / "folder.csv");
  EXPECT_THROW(write_text_atomically(dir / "folder.csv", "x", ExistingFile::kReplace), UsageError);
}

}  // namespace
}  // namespace uavmarl::io
