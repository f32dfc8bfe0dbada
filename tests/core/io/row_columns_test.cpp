#include "core/io/row_columns.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace uavmarl::h5 {
namespace {

enum class Level : int { kLow = 0, kHigh = 2 };

struct Sample {
  std::string site;
  int count = 0;
  Level level = Level::kLow;
  double x = 0, y = 0;
};

RowColumns<Sample> sample_columns() {
  return RowColumns<Sample>()
      .add<std::string>("site", "where it was taken", &Sample::site)
      .add<std::int32_t>("count", "how many", &Sample::count)
      .add<std::int8_t>("level", "0 low, 2 high", &Sample::level)
      .add<double>("distance_m", "from the origin, metres",
                   [](const Sample& s) { return s.x + s.y; });
}

TEST(RowColumns, EachColumnInItsOrderTypeAndValues) {
  const std::vector<Sample> rows = {{"a", 3, Level::kHigh, 1, 2}, {"b", 4, Level::kLow, 0, 0.5}};
  const Table table = sample_columns().table(rows);
  EXPECT_EQ(table.schema(), (Schema{{"site", ColumnType::kString},
                                    {"count", ColumnType::kInt32},
                                    {"level", ColumnType::kInt8},
                                    {"distance_m", ColumnType::kFloat64}}));
  EXPECT_EQ(table.column<std::string>("site"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(table.column<std::int32_t>("count"), (std::vector<std::int32_t>{3, 4}));
  EXPECT_EQ(table.column<std::int8_t>("level"), (std::vector<std::int8_t>{2, 0}));
  EXPECT_EQ(table.column<double>("distance_m"), (std::vector<double>{3.0, 0.5}));
}

TEST(RowColumns, NoRowsGiveEveryColumnEmpty) {
  const Table table = sample_columns().table(std::vector<Sample>{});
  EXPECT_EQ(table.num_columns(), 4u);
  EXPECT_EQ(table.num_rows(), 0u);
}

TEST(RowColumns, ABadOrRepeatedNameThrowsWhenTheTableIsBuilt) {
  const auto repeated = sample_columns().add<double>("count", "again", &Sample::x);
  EXPECT_THROW(repeated.table(std::vector<Sample>{}), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::h5
