#include "core/config/config.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/config/ini_source.h"
#include "core/error.h"

namespace uavmarl::config {
namespace {

Schema test_schema() {
  Schema schema;
  schema.add(integer_key("fleet.size", 8, "UAVs", "Fleet size N").at_least(1).with_alias("fleet"));
  schema.add(real_key("tasks.arrival_rate", 0.2, "1/step", "Arrival probability").in_range(0, 1));
  schema.add(count_key("train.env_steps", 2000000, "steps", "Training steps").at_least(1));
  schema.add(bool_key("comm.relay", false, "Relay positions"));
  schema.add(string_key("run.out", "", "Result file"));
  schema.add(choice_key("a2c.loss_reduction", "sum", {"sum", "mean"}, "Loss reduction"));
  schema.add(integer_key("tasks.max_active", 10, "tasks", "Most active tasks").at_least(1));
  return schema;
}

std::string set_error(Config& config, std::string_view key, std::string_view text,
                      std::string_view origin = kCommandLineOrigin) {
  try {
    config.set(key, text, origin);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error setting " << key << " = " << text;
  return "";
}

TEST(Config, StartsAtTheDefaults) {
  const Config config(test_schema());
  EXPECT_EQ(config.get_int("fleet.size"), 8);
  EXPECT_DOUBLE_EQ(config.get_real("tasks.arrival_rate"), 0.2);
  EXPECT_EQ(config.get_count("train.env_steps"), 2000000);
  EXPECT_FALSE(config.get_bool("comm.relay"));
  EXPECT_EQ(config.get_string("run.out"), "");
  EXPECT_EQ(config.get_string("a2c.loss_reduction"), "sum");
  EXPECT_EQ(config.origin("fleet.size"), "default");
  EXPECT_TRUE(config.is_default("fleet.size"));
}

TEST(Config, SetParsesValidatesAndRecordsTheOrigin) {
  Config config(test_schema());
  config.set("fleet.size", "12", "x.ini:4");
  config.set("train.env_steps", "1.5M", kCommandLineOrigin);
  config.set("comm.relay", "yes", kCommandLineOrigin);
  config.set("run.out", "my results/x.h5", kCommandLineOrigin);
  EXPECT_EQ(config.get_int("fleet.size"), 12);
  EXPECT_EQ(config.origin("fleet.size"), "x.ini:4");
  EXPECT_EQ(config.get_count("train.env_steps"), 1500000);
  EXPECT_TRUE(config.get_bool("comm.relay"));
  EXPECT_EQ(config.get_string("run.out"), "my results/x.h5");
  EXPECT_EQ(config.get_text("train.env_steps"), "1500000");
  EXPECT_EQ(config.get_text("comm.relay"), "true");
  // Later wins.
  config.set("fleet.size", "4", kCommandLineOrigin);
  EXPECT_EQ(config.get_int("fleet.size"), 4);
  EXPECT_EQ(config.origin("fleet.size"), "command line");
}

TEST(Config, BadValueKeepsThePreviousValue) {
  Config config(test_schema());
  EXPECT_EQ(set_error(config, "fleet.size", "0"),
            "fleet.size: '0' is out of range (origin: command line); allowed: integer >= 1");
  EXPECT_EQ(config.get_int("fleet.size"), 8);
  EXPECT_EQ(config.origin("fleet.size"), "default");
}

TEST(Config, ErrorsNameKeyOriginValueAndAllowed) {
  Config config(test_schema());
  EXPECT_EQ(set_error(config, "train.env_steps", "-2", "x.ini:7"),
            "train.env_steps: '-2' is out of range (origin: x.ini:7); allowed: count >= 1 "
            "(e.g. 2000000, 2e6, 2M, 500k)");
  EXPECT_EQ(set_error(config, "tasks.arrival_rate", "0.2x"),
            "tasks.arrival_rate: '0.2x' is not a real number (origin: command line); allowed: "
            "real in [0, 1]");
  EXPECT_EQ(set_error(config, "fleet.size", "8.5"),
            "fleet.size: '8.5' is not an integer (origin: command line); allowed: integer >= 1");
  EXPECT_EQ(set_error(config, "a2c.loss_reduction", "max"),
            "a2c.loss_reduction: 'max' is not one of the choices (origin: command line); "
            "allowed: one of: sum, mean");
}

TEST(Config, UnknownKeyListsCloseMatchesOrTheSection) {
  Config config(test_schema());
  EXPECT_EQ(set_error(config, "fleet.sise", "3", "x.ini:2"),
            "unknown key 'fleet.sise' (origin: x.ini:2); did you mean fleet.size?");
  EXPECT_EQ(set_error(config, "tasks.zzzzzzzzzz", "3"),
            "unknown key 'tasks.zzzzzzzzzz' (origin: command line); keys in [tasks]: "
            "tasks.arrival_rate, tasks.max_active");
  // Aliases are command-line spellings, not keys.
  EXPECT_NE(set_error(config, "fleet", "3").find("unknown key 'fleet'"), std::string::npos);
}

TEST(Config, WrongGetterOrMissingKeyIsAProgrammingError) {
  const Config config(test_schema());
  EXPECT_THROW(config.get_bool("fleet.size"), std::invalid_argument);
  EXPECT_THROW(config.get_int("tasks.arrival_rate"), std::invalid_argument);
  EXPECT_THROW(config.get_string("fleet.size"), std::invalid_argument);
  EXPECT_THROW(config.get_int("no.such"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(config.get_real("fleet.size"), 8.0);  // integers read as reals too
}

TEST(Config, GetIntRefusesACountBeyondInt) {
  Config config(test_schema());
  config.set("train.env_steps", "5G", kCommandLineOrigin);
  EXPECT_EQ(config.get_count("train.env_steps"), 5000000000);
  EXPECT_THROW(config.get_int("train.env_steps"), std::invalid_argument);
}

TEST(Config, ToIniGroupsBySectionInDeclarationOrder) {
  const std::string ini = Config(test_schema()).to_ini(false);
  EXPECT_EQ(ini,
            "[fleet]\nsize = 8\n\n"
            "[tasks]\narrival_rate = 0.2\nmax_active = 10\n\n"
            "[train]\nenv_steps = 2000000\n\n"
            "[comm]\nrelay = false\n\n"
            "[run]\nout =\n\n"
            "[a2c]\nloss_reduction = sum\n");
  const std::string commented = Config(test_schema()).to_ini();
  EXPECT_NE(commented.find("# Fleet size N [UAVs]; integer >= 1\nsize = 8\n"), std::string::npos);
}

TEST(Config, ToIniRoundTripsEveryValue) {
  Config config(test_schema());
  config.set("fleet.size", "16", kCommandLineOrigin);
  config.set("tasks.arrival_rate", "0.30000000000000004", kCommandLineOrigin);
  config.set("train.env_steps", "2.5e6", kCommandLineOrigin);
  config.set("comm.relay", "on", kCommandLineOrigin);
  config.set("run.out", "  odd # name; with \"quotes\" and \\ back\tslash ", kCommandLineOrigin);
  config.set("a2c.loss_reduction", "mean", kCommandLineOrigin);
  for (bool comments : {true, false}) {
    Config read_back(test_schema());
    apply_ini_text(read_back, config.to_ini(comments), "config attribute");
    EXPECT_EQ(read_back, config);
    EXPECT_EQ(read_back.get_string("run.out"), config.get_string("run.out"));
    EXPECT_EQ(read_back.get_real("tasks.arrival_rate"), 0.30000000000000004);
  }
  EXPECT_FALSE(Config(test_schema()) == config);
}

TEST(Config, KeysDeclaredLaterAreNotPartOfAnEarlierConfig) {
  Schema schema = test_schema();
  const Config before(schema);
  schema.add(real_key("ppo.lr", 5e-5, "", "Learning rate"));
  const Config after(schema);
  EXPECT_FALSE(before.schema().contains("ppo.lr"));
  EXPECT_DOUBLE_EQ(after.get_real("ppo.lr"), 5e-5);
}

}  // namespace
}  // namespace uavmarl::config
