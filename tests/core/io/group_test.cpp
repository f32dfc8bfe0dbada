#include "core/io/group.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/file.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

TEST(Group, NestedPathCreatesIntermediateGroups) {
  const test::ScratchDir dir;
  File file = File::create(dir / "g.h5");
  create_group(file, "eval/trajectories/0");
  create_group(file, "eval/trajectories/1");
  EXPECT_TRUE(exists(file, "eval"));
  EXPECT_TRUE(exists(file, "eval/trajectories/0"));
  EXPECT_TRUE(exists(file, "/eval/trajectories/1"));
  EXPECT_EQ(list_members(open_group(file, "eval/trajectories")),
            (std::vector<std::string>{"0", "1"}));
  EXPECT_EQ(list_members(file), (std::vector<std::string>{"eval"}));
}

TEST(Group, ExistsIsFalseForMissingPartsWithoutThrowing) {
  const test::ScratchDir dir;
  File file = File::create(dir / "g.h5");
  const std::vector<std::int8_t> data = {1};
  write_array<std::int8_t>(file, "train/actions", data.data(), {1});
  EXPECT_TRUE(exists(file, "train/actions"));
  EXPECT_TRUE(exists(file, "/"));
  EXPECT_FALSE(exists(file, "train/curve"));
  EXPECT_FALSE(exists(file, "missing/curve"));
  EXPECT_FALSE(exists(file, "train/actions/below"));  // a dataset has no members
}

TEST(Group, CreateExistingOrOpenMissingIsARunError) {
  const test::ScratchDir dir;
  File file = File::create(dir / "g.h5");
  create_group(file, "scenario");
  EXPECT_THROW(create_group(file, "scenario"), RunError);
  try {
    open_group(file, "train");
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find("g.h5:/train"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(require_group(file, "scenario"));
  EXPECT_NO_THROW(require_group(file, "train/checkpoint"));
  EXPECT_TRUE(exists(file, "train/checkpoint"));
}

TEST(File, OpeningAMissingOrNonHdf5FileIsARunErrorNamingIt) {
  const test::ScratchDir dir;
  try {
    File::open_read_only(dir / "absent.h5");
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find("absent.h5"), std::string::npos) << error.what();
  }
  std::ofstream(dir / "text.h5") << "not HDF5\n";
  EXPECT_THROW(File::open_read_only(dir / "text.h5"), RunError);
  EXPECT_THROW(File::create(dir / "no_such_dir" / "x.h5"), RunError);
}

TEST(File, ReadOnlyFileRejectsWrites) {
  const test::ScratchDir dir;
  File::create(dir / "g.h5").close();
  const File file = File::open_read_only(dir / "g.h5");
  EXPECT_THROW(create_group(file, "train"), RunError);
}

}  // namespace
}  // namespace uavmarl::h5
