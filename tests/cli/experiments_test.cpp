// Every INI file shipped under experiments/ must stay valid: each resolves and runs one
// short evaluation, so a renamed key or a bad value in an experiment fails here first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;

TEST(ExperimentFiles, EveryShippedIniRuns) {
  int checked = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(std::string(UAVMARL_SOURCE_DIR) + "/experiments")) {
    if (entry.path().extension() != ".ini") continue;
    test::ScratchDir dir;
    const auto r = test::run_uavmarl(
        "eval --config '" + entry.path().string() + "' --episodes 2 --out x.h5 --quiet",
        dir.path());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

// A file with a [sweep] section describes a whole sweep on top of experiments/paper/paper.ini:
// its axes must list.
TEST(ExperimentFiles, EverySweepFileListsItsCells) {
  const std::string root = std::string(UAVMARL_SOURCE_DIR) + "/experiments";
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".ini") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("[sweep]") == std::string::npos) continue;
    test::ScratchDir dir;
    const auto r = test::run_uavmarl("sweep --config '" + root + "/paper/paper.ini' --config '" +
                                         entry.path().string() + "' --list",
                                     dir.path());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    EXPECT_NE(r.output.find("cells in"), std::string::npos) << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace uavmarl
