// key_differences (core/config/key_differences.h): every differing key in schema order,
// a stored key the schema lacks first, and the keys a filter leaves out skipped.
#include "core/config/key_differences.h"

#include <gtest/gtest.h>

#include "core/config/schema.h"

namespace uavmarl::config {
namespace {

Schema test_schema() {
  Schema schema;
  schema.add(integer_key("fleet.size", 8, "UAVs", "Fleet size N").at_least(1));
  schema.add(real_key("tasks.arrival_rate", 0.2, "1/step", "Arrival probability").in_range(0, 1));
  schema.add(string_key("run.out", "", "Result file"));
  schema.add(string_key("scenario.file", "", "Facility file"));
  return schema;
}

TEST(KeyDifferences, ListsEveryDifferingKeyInSchemaOrder) {
  const Schema schema = test_schema();
  Config a(schema), b(schema);
  EXPECT_TRUE(key_differences(a, b).empty());
  b.set("tasks.arrival_rate", "0.3", "test");
  b.set("fleet.size", "12", "test");
  const auto d = key_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key, "fleet.size");
  EXPECT_EQ(d[0].stored, "8");
  EXPECT_EQ(d[0].wanted, "12");
  EXPECT_EQ(d[1].key, "tasks.arrival_rate");
}

TEST(KeyDifferences, StoredTextUnknownKeysComeFirstAndFilteredKeysAreSkipped) {
  const Schema schema = test_schema();
  Config wanted(schema);
  wanted.set("run.out", "b.h5", "test");
  const std::string stored =
      "fleet.size = 10\nrun.out = a.h5\nscenario.file = \"x # y.csv\"\nold.key = 3\n";
  const auto all = stored_key_differences(stored, wanted, "f.h5");
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].key, "old.key");
  EXPECT_EQ(all[0].wanted, "(no such key)");
  EXPECT_EQ(all[1].key, "fleet.size");
  EXPECT_EQ(all[2].key, "run.out");
  EXPECT_EQ(all[3].key, "scenario.file");
  EXPECT_EQ(all[3].stored, "x # y.csv");  // a quoted value survives the round trip
  const auto some = stored_key_differences(stored, wanted, "f.h5", [](std::string_view key) {
    return key == "run.out" || key == "old.key";
  });
  ASSERT_EQ(some.size(), 2u);
  EXPECT_EQ(some[0].key, "fleet.size");
}

}  // namespace
}  // namespace uavmarl::config
