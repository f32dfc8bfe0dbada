// Every Python script under experiments/ and results/ (a file a user runs: it has a
// `__main__` block; a module such as results/result_file.py is run through the scripts that
// import it) is run by some test: each one's file name appears in a file under tests/. A script
// that parses another command's output, or reads a result file, breaks silently when that output
// changes unless a test runs it (experiments/python/bench_batched.py once did).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/docs/markdown.h"

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = UAVMARL_SOURCE_DIR;

using uavmarl::test::read_text;

TEST(ScriptsTested, EveryScriptIsNamedByATest) {
  std::string tests;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / "tests")) {
    if (entry.is_regular_file()) tests += read_text(entry.path());
  }
  int scripts = 0;
  for (const char* folder : {"experiments", "results"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".py") continue;
      if (read_text(entry.path()).find("__main__") == std::string::npos) continue;
      ++scripts;
      const std::string name = entry.path().filename().string();
      EXPECT_NE(tests.find(name), std::string::npos)
          << fs::relative(entry.path(), kRoot).string() << " is run by no test under tests/";
    }
  }
  EXPECT_GT(scripts, 0);
}

}  // namespace
