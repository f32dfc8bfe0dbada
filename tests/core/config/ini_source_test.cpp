#include "core/config/ini_source.h"

#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include "core/config/text_file.h"
#include "core/error.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::config {
namespace {

using uavmarl::test::ScratchDir;

Schema test_schema() {
  Schema schema;
  schema.add(integer_key("fleet.size", 8, "UAVs", "Fleet size N").at_least(1));
  schema.add(real_key("tasks.arrival_rate", 0.2, "1/step", "Arrivals").in_range(0, 1));
  schema.add(integer_key("tasks.max_active", 10, "tasks", "Most active").at_least(1));
  return schema;
}

std::string apply_error(const std::string& path) {
  Config config(test_schema());
  try {
    apply_ini_file(config, path);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(ApplyIniFile, SetsKeysWithFileAndLineAsOrigin) {
  const ScratchDir dir;
  const std::string path =
      dir.write("x.ini", "# experiment\n[fleet]\nsize = 12\n\n[tasks]\narrival_rate = 0.3\n");
  Config config(test_schema());
  apply_ini_file(config, path);
  EXPECT_EQ(config.get_int("fleet.size"), 12);
  EXPECT_EQ(config.origin("fleet.size"), path + ":3");
  EXPECT_DOUBLE_EQ(config.get_real("tasks.arrival_rate"), 0.3);
  EXPECT_EQ(config.origin("tasks.arrival_rate"), path + ":6");
  EXPECT_EQ(config.origin("tasks.max_active"), "default");
}

TEST(ApplyIniFile, UnknownKeyNamesFileAndLine) {
  const ScratchDir dir;
  const std::string path = dir.write("x.ini", "[fleet]\nsize = 12\n[tasks]\narival_rate = 0.3\n");
  EXPECT_EQ(apply_error(path), "unknown key 'tasks.arival_rate' (origin: " + path +
                                   ":4); did you mean tasks.arrival_rate?");
}

TEST(ApplyIniFile, BadValueNamesFileAndLine) {
  const ScratchDir dir;
  const std::string path = dir.write("x.ini", "[fleet]\n\nsize = -1  # oops\n");
  EXPECT_EQ(apply_error(path),
            "fleet.size: '-1' is out of range (origin: " + path + ":3); allowed: integer >= 1");
}

TEST(ApplyIniFile, MalformedLineNamesFileAndLine) {
  const ScratchDir dir;
  const std::string path = dir.write("x.ini", "[fleet]\nsize: 12\n");
  EXPECT_EQ(apply_error(path),
            path + ":2: expected 'key = value', '[section]' or a comment, got 'size: 12'");
}

TEST(ApplyIniFile, MissingFileAndDirectory) {
  const ScratchDir dir;
  EXPECT_EQ(apply_error(dir.file("nope.ini")),
            "config file '" + dir.file("nope.ini") + "' not found");
  std::filesystem::create_directory(dir.file("sub"));
  EXPECT_EQ(apply_error(dir.file("sub")),
            "config file '" + dir.file("sub") + "' is a directory, not a file");
}

TEST(ApplyIniFile, UnreadableFile) {
  const ScratchDir dir;
  const std::string path = dir.write("locked.ini", "[fleet]\nsize = 3\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  if (std::ifstream(path).good()) GTEST_SKIP() << "running as root: permissions not enforced";
  EXPECT_EQ(apply_error(path), "cannot read config file '" + path + "': Permission denied");
}

TEST(ApplyIniFile, BinaryFileIsRefused) {
  const ScratchDir dir;
  const std::string hdf5 = dir.write("model.h5", std::string("\x89HDF\r\n\x1a\n\0\0\0", 11));
  EXPECT_EQ(apply_error(hdf5), hdf5 + ":1: not a text file (invalid UTF-8)");
  const std::string nul = dir.write("nul.ini", std::string("[fleet]\nsize = 3\0\n", 17));
  EXPECT_EQ(apply_error(nul), nul + ":2: not a text file (NUL byte)");
  const std::string latin1 = dir.write("latin1.ini", "[fleet]\n# caf\xE9\nsize = 3\n");
  EXPECT_EQ(apply_error(latin1), latin1 + ":2: not a text file (invalid UTF-8)");
}

TEST(ApplyIniFile, EmptyFileChangesNothing) {
  const ScratchDir dir;
  Config config(test_schema());
  apply_ini_file(config, dir.write("empty.ini", ""));
  EXPECT_EQ(config, Config(test_schema()));
}

TEST(ApplyIniFile, LaterFilesWin) {
  const ScratchDir dir;
  const std::string first = dir.write("a.ini", "[fleet]\nsize = 4\n[tasks]\nmax_active = 5\n");
  const std::string second = dir.write("b.ini", "fleet.size = 6\n");
  Config config(test_schema());
  apply_ini_file(config, first);
  apply_ini_file(config, second);
  EXPECT_EQ(config.get_int("fleet.size"), 6);
  EXPECT_EQ(config.get_int("tasks.max_active"), 5);
}

}  // namespace
}  // namespace uavmarl::config
