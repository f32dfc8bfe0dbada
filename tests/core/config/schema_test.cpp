#include "core/config/schema.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/config/close_matches.h"

namespace uavmarl::config {
namespace {

Schema small_schema() {
  Schema schema;
  schema.add(integer_key("fleet.size", 8, "UAVs", "Fleet size").at_least(1).with_alias("fleet"));
  schema.add(real_key("tasks.arrival_rate", 0.2, "1/step", "Arrivals").in_range(0, 1));
  schema.add(integer_key("tasks.max_active", 10, "tasks", "Most active tasks").at_least(1));
  schema.add(integer_key("grid.width", 30, "cells", "Width").at_least(1));
  return schema;
}

TEST(Schema, KeepsDeclarationOrderAndSections) {
  const Schema schema = small_schema();
  ASSERT_EQ(schema.size(), 4u);
  EXPECT_EQ(schema.keys()[1].name, "tasks.arrival_rate");
  EXPECT_EQ(schema.sections(), (std::vector<std::string>{"fleet", "tasks", "grid"}));
  EXPECT_EQ(schema.section_keys("tasks"),
            (std::vector<std::string>{"tasks.arrival_rate", "tasks.max_active"}));
  EXPECT_EQ(schema.find("fleet.size")->unit, "UAVs");
  EXPECT_EQ(schema.find_alias("fleet")->name, "fleet.size");
  EXPECT_EQ(schema.find("fleet"), nullptr);
  EXPECT_EQ(schema.find_alias("fleet.size"), nullptr);
}

TEST(Schema, IsExtensibleAfterTheFirstDeclarations) {
  Schema schema = small_schema();
  schema.add(real_key("ppo.lr", 5e-5, "", "Learning rate").above(0));
  EXPECT_TRUE(schema.contains("ppo.lr"));
  EXPECT_EQ(schema.sections().back(), "ppo");
}

TEST(Schema, RejectsDuplicateNamesAndAliases) {
  Schema schema = small_schema();
  EXPECT_THROW(schema.add(integer_key("fleet.size", 4, "", "")), std::invalid_argument);
  EXPECT_THROW(schema.add(integer_key("other.key", 4, "", "").with_alias("fleet")),
               std::invalid_argument);
  EXPECT_EQ(schema.size(), 4u);
}

TEST(Schema, RejectsBadDeclarations) {
  Schema schema;
  EXPECT_THROW(schema.add(integer_key("nodot", 1, "", "")), std::invalid_argument);
  EXPECT_THROW(schema.add(integer_key("a.b.c", 1, "", "")), std::invalid_argument);
  EXPECT_THROW(schema.add(integer_key("Fleet.size", 1, "", "")), std::invalid_argument);
  EXPECT_THROW(schema.add(integer_key("a.b", 0, "", "").at_least(1)), std::invalid_argument);
  EXPECT_THROW(schema.add(choice_key("a.c", "x", {"y"}, "")), std::invalid_argument);
  EXPECT_THROW(schema.add(integer_key("a.d", 1, "", "").with_alias("has space")),
               std::invalid_argument);
  EXPECT_EQ(schema.size(), 0u);
}

TEST(Schema, SuggestsCloseMatchesThenSectionKeysThenSections) {
  const Schema schema = small_schema();
  EXPECT_EQ(schema.suggest_for_unknown("fleet.sise"), "; did you mean fleet.size?");
  EXPECT_EQ(schema.suggest_for_unknown("tasks.max_activ"), "; did you mean tasks.max_active?");
  EXPECT_EQ(schema.suggest_for_unknown("tasks.zzzzzzzz"),
            "; keys in [tasks]: tasks.arrival_rate, tasks.max_active");
  EXPECT_EQ(schema.suggest_for_unknown("nothing.here"), "; known sections: fleet, tasks, grid");
}

TEST(CloseMatches, FindsTyposAndLeafNames) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  const std::vector<std::string> names = {"fleet.size", "fleet", "seed", "grid.width"};
  EXPECT_EQ(close_matches("flet", names), (std::vector<std::string>{"fleet"}));
  EXPECT_EQ(close_matches("size", names), (std::vector<std::string>{"fleet.size"}));
  EXPECT_EQ(close_matches("seeds", names), (std::vector<std::string>{"seed"}));
  EXPECT_TRUE(close_matches("completely-different", names).empty());
  EXPECT_EQ(join_alternatives({"a", "b", "c"}), "a, b or c");
}

}  // namespace
}  // namespace uavmarl::config
