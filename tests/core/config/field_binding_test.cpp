// FieldBindings (core/config/field_binding.h): a key's default is its field's in the
// defaults given, the section is added to every name, read and write are inverses, and
// codecs convert enums.
#include "core/config/field_binding.h"

#include <gtest/gtest.h>

#include <string>

namespace uavmarl::config {
namespace {

enum class Mode { kFast, kSafe };

struct Settings {
  int workers = 8;
  std::int64_t budget = 2'000'000;
  double rate = 0.25;
  bool verbose = false;
  std::string name = "demo";
  Mode mode = Mode::kSafe;
};

FieldBindings<Settings> bindings() {
  FieldBindings<Settings> b;
  b.bind(integer_field("workers", "workers", "Runners").at_least(1), &Settings::workers);
  b.bind(count_field("budget", "steps", "Budget").at_least(1), &Settings::budget);
  b.bind(real_field("rate", "", "Rate").in_range(0, 1), &Settings::rate);
  b.bind(bool_field("verbose", "Talk"), &Settings::verbose);
  b.bind(string_field("name", "Name"), &Settings::name);
  b.bind(choice_field("mode", {"fast", "safe"}, "Mode"), &Settings::mode,
         ChoiceCodec<Mode>{{{Mode::kFast, "fast"}, {Mode::kSafe, "safe"}}});
  return b;
}

TEST(FieldBindings, DefaultsComeFromTheStructAndNamesFromTheSection) {
  Schema schema;
  Settings defaults;
  defaults.workers = 3;  // a variant's own defaults
  bindings().declare(schema, "demo", defaults);
  ASSERT_EQ(schema.keys().size(), 6u);
  EXPECT_EQ(schema.keys()[0].name, "demo.workers");
  const Config config(schema);
  EXPECT_EQ(config.get_int("demo.workers"), 3);
  EXPECT_EQ(config.get_count("demo.budget"), 2'000'000);
  EXPECT_EQ(config.get_real("demo.rate"), 0.25);
  EXPECT_EQ(config.get_string("demo.mode"), "safe");
  EXPECT_EQ(schema.find("demo.rate")->max_value, 1.0);  // the declaration's checks are kept
}

TEST(FieldBindings, ReadTakesEveryKeyAndWriteIsItsInverse) {
  Schema schema;
  bindings().declare(schema, "demo", Settings{});
  Config config(schema);
  config.set("demo.workers", "5", "test");
  config.set("demo.budget", "3M", "test");
  config.set("demo.verbose", "yes", "test");
  config.set("demo.name", "x # y", "test");
  config.set("demo.mode", "fast", "test");
  const Settings s = bindings().read(config, "demo");
  EXPECT_EQ(s.workers, 5);
  EXPECT_EQ(s.budget, 3'000'000);
  EXPECT_TRUE(s.verbose);
  EXPECT_EQ(s.name, "x # y");
  EXPECT_EQ(s.mode, Mode::kFast);
  Config written(schema);
  bindings().write(written, "demo", s, "Settings");
  EXPECT_EQ(written, config);
}

TEST(FieldBindings, AnEmptySectionKeepsFullNames) {
  FieldBindings<Settings> b;
  b.bind(integer_field("fleet.size", "UAVs", "Fleet"), &Settings::workers);
  Schema schema;
  b.declare(schema, "", Settings{});
  EXPECT_NE(schema.find("fleet.size"), nullptr);
}

}  // namespace
}  // namespace uavmarl::config
