#include "core/io/appendable_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.h"
#include "core/io/file.h"
#include "core/io/table_io.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

const Schema kCurveSchema = {{"iteration", ColumnType::kInt64},
                             {"episode_return_mean", ColumnType::kFloat64},
                             {"learning_rate", ColumnType::kFloat32},
                             {"converged", ColumnType::kBool},
                             {"note", ColumnType::kString}};

void append_iterations(AppendableTable& curve, std::int64_t first, std::int64_t count) {
  for (std::int64_t i = first; i < first + count; ++i) {
    curve.append(i, 0.5 * static_cast<double>(i), 3e-4, i % 2 == 0, "it " + std::to_string(i));
  }
}

TEST(AppendableTable, RowsAreReadableAfterEveryAppendWhileTheFileIsOpen) {
  const test::ScratchDir dir;
  File file = File::create(dir / "c.h5");
  AppendableTable curve = AppendableTable::create(file, "train/curve", kCurveSchema);
  EXPECT_EQ(curve.rows(), 0u);
  append_iterations(curve, 0, 3);
  EXPECT_EQ(curve.rows(), 3u);
  // The flush put the rows on disk: a second, independent reader of the file sees them.
  const File reader = File::open_read_only(dir / "c.h5");
  EXPECT_EQ(read_column<std::int64_t>(reader, "train/curve", "iteration"),
            (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(AppendableTable, ReopenedTableContinuesWhereItStopped) {
  const test::ScratchDir dir;
  constexpr std::int64_t kFirstRun = 250;  // more than one chunk
  {
    File file = File::create(dir / "c.h5");
    AppendableTable curve = AppendableTable::create(file, "train/curve", kCurveSchema);
    append_iterations(curve, 0, kFirstRun);
  }
  {
    File file = File::open_read_write(dir / "c.h5");
    AppendableTable curve = AppendableTable::open(file, "train/curve");
    EXPECT_EQ(curve.schema(), kCurveSchema);
    EXPECT_EQ(curve.rows(), static_cast<hsize_t>(kFirstRun));
    append_iterations(curve, kFirstRun, 10);
  }
  const File file = File::open_read_only(dir / "c.h5");
  const std::vector<std::int64_t> iterations =
      read_column<std::int64_t>(file, "train/curve", "iteration");
  ASSERT_EQ(iterations.size(), static_cast<std::size_t>(kFirstRun + 10));
  for (std::size_t i = 0; i < iterations.size(); ++i)
    EXPECT_EQ(iterations[i], static_cast<std::int64_t>(i));
  EXPECT_EQ(read_column<std::string>(file, "train/curve", "note").back(), "it 259");
  EXPECT_EQ(read_column<bool>(file, "train/curve", "converged")[4], true);
  EXPECT_FLOAT_EQ(read_column<float>(file, "train/curve", "learning_rate")[7], 3e-4f);
}

TEST(AppendableTable, TruncateDropsTheRowsAfterACheckpoint) {
  const test::ScratchDir dir;
  File file = File::create(dir / "c.h5");
  AppendableTable curve = AppendableTable::create(file, "train/curve", kCurveSchema);
  append_iterations(curve, 0, 8);
  curve.truncate(5);
  append_iterations(curve, 5, 2);
  EXPECT_EQ(read_column<std::int64_t>(file, "train/curve", "iteration"),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(AppendableTable, AppendsAWholeTableWithTheSameSchema) {
  const test::ScratchDir dir;
  File file = File::create(dir / "c.h5");
  AppendableTable curve = AppendableTable::create(file, "train/curve", kCurveSchema);
  Table rows(kCurveSchema);
  rows.add_row(0, 1.0, 0.1, false, "a");
  rows.add_row(1, 2.0, 0.1, true, "b");
  curve.append(rows);
  EXPECT_EQ(curve.rows(), 2u);

  Table other;
  other.add_column<std::int64_t>("iteration").push_back(2);
  EXPECT_THROW(curve.append(other), std::invalid_argument);
  EXPECT_THROW(curve.append(1, 2.0), std::invalid_argument);  // too few values
  EXPECT_EQ(curve.rows(), 2u);
}

TEST(AppendableTable, OpeningAFixedSizeTableIsARunError) {
  const test::ScratchDir dir;
  File file = File::create(dir / "c.h5");
  Table fixed(kCurveSchema);
  fixed.add_row(0, 1.0, 0.1, false, "a");
  write_table(file, "eval/episodes", fixed);
  EXPECT_THROW(AppendableTable::open(file, "eval/episodes"), RunError);
}

}  // namespace
}  // namespace uavmarl::h5
