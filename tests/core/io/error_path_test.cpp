// Failed calls close whatever they opened: after each one, nothing is left open in the file.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.h"
#include "core/io/appendable_table.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/core/io/open_objects.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

class ErrorPath : public ::testing::Test {
 protected:
  void SetUp() override {
    Table table;
    table.add_column<double>("kl").push_back(0.5);
    table.add_column<std::string>("policy").push_back("ppo");
    write_table(file_, "eval/episodes", table);
    const std::vector<std::int16_t> positions = {1, 2};
    write_array<std::int16_t>(file_, "positions", positions.data(), {2});
    write_double_attr(file_, "wall_s", 1.0);
    ASSERT_EQ(testing::open_objects(file_), 0);
  }

  const test::ScratchDir dir_;
  File file_ = File::create(dir_ / "e.h5");
};

TEST_F(ErrorPath, TableReadsCloseEverything) {
  EXPECT_THROW(read_column<double>(file_, "eval/episodes", "absent"), RunError);
  EXPECT_THROW(read_column<std::int64_t>(file_, "eval/episodes", "kl"), RunError);
  EXPECT_THROW(read_column<std::string>(file_, "eval/episodes", "kl"), RunError);
  EXPECT_THROW(read_column<double>(file_, "eval/absent", "kl"), RunError);
  EXPECT_THROW(read_table(file_, "positions"), RunError);
  EXPECT_EQ(testing::open_objects(file_), 0);
}

TEST_F(ErrorPath, WritesCloseEverything) {
  Table table;
  table.add_column<double>("kl").push_back(0.5);
  EXPECT_THROW(write_table(file_, "eval/episodes", table), RunError);
  EXPECT_THROW(write_table(file_, "positions/below", table), RunError);
  const double value = 1;
  EXPECT_THROW(write_array<double>(file_, "positions", &value, {1}), RunError);
  EXPECT_THROW(create_group(file_, "eval"), RunError);
  EXPECT_EQ(testing::open_objects(file_), 0);
}

TEST_F(ErrorPath, AttributeAndArrayReadsCloseEverything) {
  EXPECT_THROW(read_int_attr(file_, "wall_s"), RunError);
  EXPECT_THROW(read_string_attr(file_, "absent"), RunError);
  EXPECT_THROW(read_array<float>(file_, "positions"), RunError);
  EXPECT_THROW(open_group(file_, "positions"), RunError);
  EXPECT_FALSE(exists(file_, "positions/below"));
  EXPECT_EQ(testing::open_objects(file_), 0);
}

TEST_F(ErrorPath, AppendableTableFailuresCloseEverything) {
  EXPECT_THROW(AppendableTable::open(file_, "eval/episodes"), RunError);
  {
    AppendableTable curve =
        AppendableTable::create(file_, "train/curve", {{"iteration", ColumnType::kInt64}});
    EXPECT_THROW(curve.append("not a number"), std::invalid_argument);
  }
  EXPECT_EQ(testing::open_objects(file_), 0);
}

}  // namespace
}  // namespace uavmarl::h5
