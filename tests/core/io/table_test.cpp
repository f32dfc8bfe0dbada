#include "core/io/table.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uavmarl::h5 {
namespace {

TEST(Table, AddRowConvertsEachValueToItsColumnType) {
  Table table;
  table.add_column<std::int64_t>("episode");
  table.add_column<float>("return");
  table.add_column<bool>("success");
  table.add_column<std::string>("policy");
  table.add_row(3, 1.5, true, "ppo");
  table.add_row(std::size_t{4}, 2, false, std::string("a2c"));

  ASSERT_EQ(table.num_rows(), 2u);
  EXPECT_EQ(table.column<std::int64_t>("episode"), (std::vector<std::int64_t>{3, 4}));
  EXPECT_EQ(table.column<float>("return"), (std::vector<float>{1.5f, 2.0f}));
  EXPECT_EQ(table.column<bool>("success"), (std::vector<bool>{true, false}));
  EXPECT_EQ(table.column<std::string>("policy"), (std::vector<std::string>{"ppo", "a2c"}));
}

TEST(Table, ColumnReferencesStayValidAsColumnsAreAdded) {
  Table table;
  auto& episode = table.add_column<std::int32_t>("episode");
  episode.push_back(7);
  for (int i = 0; i < 64; ++i) table.add_column<double>("extra_" + std::to_string(i));
  episode.push_back(8);
  EXPECT_EQ(table.column<std::int32_t>("episode"), (std::vector<std::int32_t>{7, 8}));
}

TEST(Table, RejectsBadAndRepeatedNames) {
  Table table;
  table.add_column<double>("wall_s");
  EXPECT_THROW(table.add_column<double>("wall_s"), std::invalid_argument);
  EXPECT_THROW(table.add_column<double>("Wall"), std::invalid_argument);
  EXPECT_THROW(table.add_column<double>("1st"), std::invalid_argument);
  EXPECT_THROW(table.add_column<double>(""), std::invalid_argument);
  EXPECT_THROW(table.add_column<double>("mission time"), std::invalid_argument);
}

TEST(Table, RejectsValuesThatDoNotFitAndLeavesTheTableUnchanged) {
  Table table;
  table.add_column<std::int8_t>("action");
  table.add_column<std::string>("name");
  EXPECT_THROW(table.add_row(1.5, "x"), std::invalid_argument);   // real into int8
  EXPECT_THROW(table.add_row(300, "x"), std::invalid_argument);   // out of int8 range
  EXPECT_THROW(table.add_row(1, 2), std::invalid_argument);       // integer into string
  EXPECT_THROW(table.add_row(true, "x"), std::invalid_argument);  // bool into int8
  EXPECT_THROW(table.add_row(1), std::invalid_argument);          // too few values
  EXPECT_EQ(table.num_rows(), 0u);
  EXPECT_EQ(table.column<std::string>("name").size(), 0u);
}

TEST(Table, ColumnOfTheWrongTypeOrNameThrows) {
  Table table;
  table.add_column<double>("kl");
  EXPECT_THROW(table.column<float>("kl"), std::invalid_argument);
  EXPECT_THROW(table.column<double>("entropy"), std::invalid_argument);
}

TEST(Table, RaggedColumnsAreReported) {
  Table table;
  table.add_column<double>("a").push_back(1.0);
  table.add_column<double>("b");
  EXPECT_THROW(table.check_rectangular(), std::invalid_argument);
  EXPECT_THROW(table.add_row(1.0, 2.0), std::invalid_argument);
}

TEST(Table, SchemaRoundTripsThroughTheConstructor) {
  const Schema schema = {{"iteration", ColumnType::kInt64}, {"kl", ColumnType::kFloat64}};
  const Table table(schema);
  EXPECT_EQ(table.schema(), schema);
  EXPECT_EQ(table.num_rows(), 0u);
}

}  // namespace
}  // namespace uavmarl::h5
