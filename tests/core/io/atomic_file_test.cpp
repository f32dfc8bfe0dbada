#include "core/io/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "core/io/attribute.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

namespace fs = std::filesystem;

std::string read_marker(const fs::path& path) {
  const File file = File::open_read_only(path);
  return read_string_attr(file, "marker");
}

void write_marked_file(const fs::path& path, const std::string& marker) {
  AtomicOutputFile output(path, ExistingFile::kReplace);
  write_string_attr(output.file(), "marker", marker);
  output.commit();
}

TEST(AtomicOutputFile, WritesToPartialAndRenamesOnCommit) {
  const test::ScratchDir dir;
  const fs::path final_path = dir / "results" / "exp" / "ppo-n4-l1-s0.h5";
  AtomicOutputFile output(final_path, ExistingFile::kRefuse);
  EXPECT_EQ(output.partial_path(), dir / "results" / "exp" / "ppo-n4-l1-s0.h5.partial");
  write_string_attr(output.file(), "marker", "new");
  EXPECT_TRUE(fs::exists(output.partial_path()));
  EXPECT_FALSE(fs::exists(final_path));
  output.commit();
  EXPECT_FALSE(fs::exists(output.partial_path()));
  EXPECT_EQ(read_marker(final_path), "new");
}

TEST(AtomicOutputFile, DroppedWithoutCommitRemovesThePartialFile) {
  const test::ScratchDir dir;
  const fs::path final_path = dir / "run.h5";
  try {
    AtomicOutputFile output(final_path, ExistingFile::kRefuse);
    write_string_attr(output.file(), "marker", "half");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(dir / "run.h5.partial"));
  EXPECT_FALSE(fs::exists(final_path));
}

TEST(AtomicOutputFile, ExistingFileIsRefusedWithoutOverwrite) {
  const test::ScratchDir dir;
  const fs::path final_path = dir / "run.h5";
  write_marked_file(final_path, "old");
  try {
    AtomicOutputFile output(final_path, ExistingFile::kRefuse);
    FAIL() << "expected UsageError";
  } catch (const UsageError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(final_path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  }
  EXPECT_EQ(read_marker(final_path), "old");
  EXPECT_FALSE(fs::exists(dir / "run.h5.partial"));
}

TEST(AtomicOutputFile, OverwriteReplacesTheOldFileOnlyAtCommit) {
  const test::ScratchDir dir;
  const fs::path final_path = dir / "run.h5";
  write_marked_file(final_path, "old");
  {
    AtomicOutputFile abandoned(final_path, ExistingFile::kReplace);
    write_string_attr(abandoned.file(), "marker", "abandoned");
  }
  EXPECT_EQ(read_marker(final_path), "old");

  AtomicOutputFile output(final_path, ExistingFile::kReplace);
  write_string_attr(output.file(), "marker", "new");
  output.file().flush();
  EXPECT_EQ(read_marker(final_path), "old");
  output.commit();
  EXPECT_EQ(read_marker(final_path), "new");
}

TEST(AtomicOutputFile, DirectoryBelowARegularFileIsAUsageErrorNamingIt) {
  const test::ScratchDir dir;
  std::ofstream(dir / "plain") << "a file, not a directory\n";
  const fs::path final_path = dir / "plain" / "sub" / "run.h5";
  try {
    AtomicOutputFile output(final_path, ExistingFile::kRefuse);
    FAIL() << "expected UsageError";
  } catch (const UsageError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find((dir / "plain").string()), std::string::npos) << message;
  }
}

TEST(AtomicOutputFile, ExistingDirectoryAtTheFinalPathIsAUsageError) {
  const test::ScratchDir dir;
  fs::create_directories(dir / "run.h5");
  EXPECT_THROW(AtomicOutputFile(dir / "run.h5", ExistingFile::kReplace), UsageError);
}

TEST(AtomicOutputFile, KeptPartialFileIsReopenedToResume) {
  const test::ScratchDir dir;
  const fs::path final_path = dir / "run.h5";
  {
    AtomicOutputFile output(final_path, ExistingFile::kRefuse);
    write_string_attr(output.file(), "marker", "first half");
    output.keep_partial();
  }
  ASSERT_TRUE(fs::exists(dir / "run.h5.partial"));
  AtomicOutputFile resumed = AtomicOutputFile::reopen_partial(final_path, ExistingFile::kRefuse);
  EXPECT_EQ(read_string_attr(resumed.file(), "marker"), "first half");
  write_string_attr(resumed.file(), "marker", "complete");
  resumed.commit();
  EXPECT_EQ(read_marker(final_path), "complete");
  EXPECT_THROW(AtomicOutputFile::reopen_partial(dir / "other.h5", ExistingFile::kRefuse),
               UsageError);
}

TEST(AtomicOutputFile, MovedFileIsCommittedOnceByItsNewOwner) {
  const test::ScratchDir dir;
  AtomicOutputFile first(dir / "run.h5", ExistingFile::kRefuse);
  AtomicOutputFile second = std::move(first);
  write_string_attr(second.file(), "marker", "moved");
  second.commit();
  EXPECT_EQ(read_marker(dir / "run.h5"), "moved");
}

}  // namespace
}  // namespace uavmarl::h5
