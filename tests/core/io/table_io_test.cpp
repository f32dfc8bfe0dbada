#include "core/io/table_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "core/error.h"
#include "core/io/dataset.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

// Every column type, with its extreme values and a non-ASCII string.
Table every_type_table() {
  Table table;
  table.add_column<std::int8_t>("i8") = {-128, 0, 127};
  table.add_column<std::int16_t>("i16") = {-32768, 1, 32767};
  table.add_column<std::int32_t>("i32") = {std::numeric_limits<std::int32_t>::min(), 2,
                                           std::numeric_limits<std::int32_t>::max()};
  table.add_column<std::int64_t>("i64") = {std::numeric_limits<std::int64_t>::min(), 3,
                                           std::numeric_limits<std::int64_t>::max()};
  table.add_column<std::uint8_t>("u8") = {0, 128, 255};
  table.add_column<float>("f32") = {-1.5f, 0.0f, 1048576.5f};
  table.add_column<double>("f64") = {-2.5, 1e-300, 6.02214076e23};
  table.add_column<bool>("flag") = {true, false, true};
  table.add_column<std::string>("name") = {"Ixelles", "", "Saint-Gilles \xC3\xA9t\xC3\xA9"};
  return table;
}

// HDF5's view of one dataset's creation properties.
struct StoredLayout {
  H5D_layout_t layout;
  std::vector<H5Z_filter_t> filters;
  unsigned gzip_level = 0;
};

StoredLayout stored_layout(const Dataset& dataset) {
  StoredLayout result{};
  const hid_t plist = H5Dget_create_plist(dataset.id());
  result.layout = H5Pget_layout(plist);
  for (int i = 0; i < H5Pget_nfilters(plist); ++i) {
    unsigned flags = 0;
    std::size_t count = 1;
    unsigned values[1] = {0};
    unsigned config = 0;
    const H5Z_filter_t filter = H5Pget_filter2(plist, static_cast<unsigned>(i), &flags, &count,
                                               values, 0, nullptr, &config);
    result.filters.push_back(filter);
    if (filter == H5Z_FILTER_DEFLATE) result.gzip_level = values[0];
  }
  H5Pclose(plist);
  return result;
}

TEST(TableIo, EveryColumnTypeRoundTrips) {
  const test::ScratchDir dir;
  const Table written = every_type_table();
  {
    File file = File::create(dir / "t.h5");
    write_table(file, "eval/episodes", written);
    file.close();
  }
  const File file = File::open_read_only(dir / "t.h5");
  const Table read = read_table(file, "eval/episodes");
  ASSERT_EQ(read.schema(), written.schema());
  for (std::size_t i = 0; i < written.num_columns(); ++i) {
    EXPECT_EQ(read.column_data(i), written.column_data(i)) << written.column_name(i);
  }
}

TEST(TableIo, ColumnsReadAsDoubleIntegerAndString) {
  const test::ScratchDir dir;
  File file = File::create(dir / "t.h5");
  write_table(file, "eval/episodes", every_type_table());

  EXPECT_EQ(table_rows(file, "eval/episodes"), 3u);
  EXPECT_EQ(
      table_fields(file, "eval/episodes"),
      (std::vector<std::string>{"i8", "i16", "i32", "i64", "u8", "f32", "f64", "flag", "name"}));
  EXPECT_EQ(read_column<double>(file, "eval/episodes", "i16"),
            (std::vector<double>{-32768, 1, 32767}));
  EXPECT_EQ(read_column<double>(file, "eval/episodes", "f32"),
            (std::vector<double>{-1.5, 0.0, 1048576.5}));
  EXPECT_EQ(read_column<std::int64_t>(file, "eval/episodes", "u8"),
            (std::vector<std::int64_t>{0, 128, 255}));
  EXPECT_EQ(read_column<std::string>(file, "/eval/episodes", "name")[2],
            "Saint-Gilles \xC3\xA9t\xC3\xA9");
  EXPECT_EQ(read_column<bool>(file, "eval/episodes", "flag"),
            (std::vector<bool>{true, false, true}));
}

TEST(TableIo, WrongFieldOrKindIsARunErrorNamingFileAndField) {
  const test::ScratchDir dir;
  File file = File::create(dir / "t.h5");
  write_table(file, "eval/episodes", every_type_table());
  try {
    read_column<double>(file, "eval/episodes", "missing_field");
    FAIL() << "expected RunError";
  } catch (const RunError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("t.h5:/eval/episodes"), std::string::npos) << message;
    EXPECT_NE(message.find("missing_field"), std::string::npos) << message;
    EXPECT_NE(message.find("fields: i8, i16"), std::string::npos) << message;
  }
  EXPECT_THROW(read_column<std::int64_t>(file, "eval/episodes", "f64"), RunError);
  EXPECT_THROW(read_column<std::string>(file, "eval/episodes", "i8"), RunError);
  EXPECT_THROW(read_column<double>(file, "eval/missing", "i8"), RunError);
}

TEST(TableIo, EmptyTableKeepsItsSchema) {
  const test::ScratchDir dir;
  Table empty;
  empty.add_column<std::int64_t>("episode");
  empty.add_column<std::string>("policy");
  File file = File::create(dir / "t.h5");
  write_table(file, "eval/episodes", empty);

  EXPECT_EQ(table_rows(file, "eval/episodes"), 0u);
  const Table read = read_table(file, "eval/episodes");
  EXPECT_EQ(read.schema(), empty.schema());
  EXPECT_EQ(read.num_rows(), 0u);
  EXPECT_TRUE(read_column<std::string>(file, "eval/episodes", "policy").empty());
}

TEST(TableIo, IsChunkedWithShuffleAndGzipLevelFour) {
  const test::ScratchDir dir;
  File file = File::create(dir / "t.h5");
  write_table(file, "eval/episodes", every_type_table());
  const StoredLayout layout = stored_layout(open_dataset(file, "eval/episodes"));
  EXPECT_EQ(layout.layout, H5D_CHUNKED);
  EXPECT_EQ(layout.filters, (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
  EXPECT_EQ(layout.gzip_level, 4u);
}

TEST(TableIo, ManyRowsSpanSeveralChunks) {
  const test::ScratchDir dir;
  Table table;
  auto& step = table.add_column<std::int64_t>("step");
  auto& label = table.add_column<std::string>("label");
  for (std::int64_t i = 0; i < 20000; ++i) {
    step.push_back(i);
    label.push_back("row " + std::to_string(i));
  }
  File file = File::create(dir / "t.h5");
  write_table(file, "big", table);
  EXPECT_EQ(read_column<std::int64_t>(file, "big", "step"), step);
  EXPECT_EQ(read_column<std::string>(file, "big", "label"), label);
}

TEST(TableIo, WritingTwiceIsARunError) {
  const test::ScratchDir dir;
  File file = File::create(dir / "t.h5");
  write_table(file, "eval/episodes", every_type_table());
  EXPECT_THROW(write_table(file, "eval/episodes", every_type_table()), RunError);
}

TEST(TableIo, TableWithoutColumnsIsRejected) {
  const test::ScratchDir dir;
  File file = File::create(dir / "t.h5");
  EXPECT_THROW(write_table(file, "nothing", Table()), std::invalid_argument);
  EXPECT_FALSE(exists(file, "nothing"));
}

}  // namespace
}  // namespace uavmarl::h5
