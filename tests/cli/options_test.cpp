#include "cli/options.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::cli {
namespace {

using uavmarl::test::ScratchDir;

config::Schema full_schema() {
  config::Schema schema;
  config::declare_run_keys(schema);
  declare_env_keys(schema);
  schema.add(config::count_key("train.env_steps", 2000000, "steps", "Training steps").at_least(1));
  return schema;
}

const CommandOptions kTrainOptions = {
    {{"overwrite", "Replace an existing result file"}},
    {{"checkpoint", "FILE", "Checkpoint to start from"}, {"axis", "KEY=VALUES", "Axis", true}}};

ParsedCommandLine parse(const std::vector<std::string>& args,
                        const CommandOptions& extra = kTrainOptions) {
  return parse_command_line(full_schema(), "train", args, extra);
}

std::string parse_error(const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no UsageError";
  return "";
}

TEST(ParseCommandLine, NoArgumentsGiveTheDefaults) {
  const ParsedCommandLine parsed = parse({});
  EXPECT_FALSE(parsed.help);
  EXPECT_EQ(parsed.config, config::Config(full_schema()));
  EXPECT_EQ(parsed.command_line, "uavmarl train");
}

TEST(ParseCommandLine, KeysAliasesAndBothSpellings) {
  const ParsedCommandLine parsed =
      parse({"--fleet.size", "12", "--arrival-rate=0.3", "--seed", "7", "--train.env_steps", "2M",
             "--episodes", "500k", "--comm.relay", "--quiet", "--eval.stochastic", "no",
             "--reward.move_cost", "-0.002", "--out", "my dir/x.h5"});
  const auto& config = parsed.config;
  EXPECT_EQ(config.get_int("fleet.size"), 12);
  EXPECT_EQ(config.origin("fleet.size"), "command line");
  EXPECT_DOUBLE_EQ(config.get_real("tasks.arrival_rate"), 0.3);
  EXPECT_EQ(config.get_int("run.seed"), 7);
  EXPECT_EQ(config.get_count("train.env_steps"), 2000000);
  EXPECT_EQ(config.get_count("eval.episodes"), 500000);
  EXPECT_TRUE(config.get_bool("comm.relay"));
  EXPECT_TRUE(config.get_bool("run.quiet"));
  EXPECT_FALSE(config.get_bool("eval.stochastic"));
  EXPECT_DOUBLE_EQ(config.get_real("reward.move_cost"), -0.002);
  EXPECT_EQ(config.get_string("run.out"), "my dir/x.h5");
  EXPECT_EQ(parsed.command_line,
            "uavmarl train --fleet.size 12 --arrival-rate=0.3 --seed 7 --train.env_steps 2M "
            "--episodes 500k --comm.relay --quiet --eval.stochastic no --reward.move_cost "
            "-0.002 --out 'my dir/x.h5'");
}

// A key set twice on the command line, under one spelling or under its alias and its full
// name, is refused naming the key and both spellings: the last setting does not win silently
// (cli/README.md). A --config file and the command line may still set the same key.
TEST(ParseCommandLine, AKeyGivenTwiceIsRefusedNamingIt) {
  EXPECT_EQ(parse_error({"--episodes", "5", "--episodes", "6"}),
            "option '--eval.episodes' is given twice (see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--seed", "1", "--seed", "2"}),
            "option '--run.seed' is given twice (see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--fleet", "4", "--fleet.size", "6"}),
            "option '--fleet.size' is given twice (as '--fleet' and '--fleet.size') (see "
            "'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--quiet", "--run.quiet", "false"}),
            "option '--run.quiet' is given twice (as '--quiet' and '--run.quiet') (see "
            "'uavmarl train --help')");
  const auto once = parse({"--fleet", "4", "--seed", "2"});
  EXPECT_EQ(once.config.get_int("fleet.size"), 4);
  EXPECT_EQ(once.config.get_int("run.seed"), 2);
}

TEST(ParseCommandLine, CommandOptionsAndCommonLists) {
  const auto parsed = parse({"--overwrite", "--checkpoint", "a.h5", "--axis", "fleet.size=4,8",
                             "--axis", "run.seed=0,1", "--plugin", "libx.so", "--plugin=liby.so"});
  EXPECT_TRUE(parsed.has_switch("overwrite"));
  EXPECT_FALSE(parsed.has_switch("stochastic"));
  EXPECT_EQ(parsed.value("checkpoint"), "a.h5");
  EXPECT_EQ(parsed.value("missing"), std::nullopt);
  EXPECT_EQ(parsed.values.at("axis"), (std::vector<std::string>{"fleet.size=4,8", "run.seed=0,1"}));
  EXPECT_EQ(parsed.plugins, (std::vector<std::string>{"libx.so", "liby.so"}));
  EXPECT_EQ(parse_error({"--checkpoint", "a.h5", "--checkpoint", "b.h5"}),
            "option '--checkpoint' is given twice (see 'uavmarl train --help')");
}

TEST(ParseCommandLine, PrecedenceDefaultPresetFilesInOrderCommandLine) {
  const ScratchDir dir;
  const std::string first = dir.write("a.ini",
                                      "[tasks]\ndeadline_urgent = 30\ndeadline_standard = 60\n"
                                      "[fleet]\nsize = 4\n");
  const std::string second = dir.write("b.ini", "[tasks]\ndeadline_standard = 70\n");
  // The preset comes after the files on the command line, yet applies before them.
  const auto parsed =
      parse({"--config", first, "--fleet", "16", "--config", second, "--preset", "paper-table"});
  const auto& config = parsed.config;
  EXPECT_EQ(config.get_int("tasks.max_active"), 10);         // default
  EXPECT_EQ(config.get_int("tasks.deadline_critical"), 10);  // preset
  EXPECT_EQ(config.get_int("tasks.deadline_urgent"), 30);    // first file over the preset
  EXPECT_EQ(config.get_int("tasks.deadline_standard"), 70);  // second file over the first
  EXPECT_EQ(config.get_int("fleet.size"), 16);               // command line over all
  EXPECT_EQ(config.origin("tasks.deadline_critical").rfind("preset paper-table:", 0), 0u);
  EXPECT_EQ(config.origin("tasks.deadline_urgent"), first + ":2");
  EXPECT_EQ(config.origin("tasks.deadline_standard"), second + ":2");
  EXPECT_EQ(parsed.config_files, (std::vector<std::string>{first, second}));
  EXPECT_EQ(parsed.presets, (std::vector<std::string>{"paper-table"}));
}

TEST(ParseCommandLine, UnknownOptionSuggestsCloseMatches) {
  EXPECT_EQ(parse_error({"--flet", "3"}),
            "unknown option '--flet'; did you mean --fleet? (see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--fleet.sise=3"}),
            "unknown option '--fleet.sise=3'; did you mean --fleet.size? "
            "(see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--overwrit"}),
            "unknown option '--overwrit'; did you mean --overwrite? (see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--zzzzzzzzzz"}),
            "unknown option '--zzzzzzzzzz' (see 'uavmarl train --help')");
  // No abbreviations.
  EXPECT_NE(parse_error({"--fle", "3"}).find("unknown option '--fle'"), std::string::npos);
}

TEST(ParseCommandLine, MissingValuesAndPositionalArgumentsAreUsageErrors) {
  EXPECT_NE(parse_error({"--fleet.size"}).find("--fleet.size"), std::string::npos);
  EXPECT_EQ(parse_error({"--out", "--seed", "3"}),
            "option '--out' needs a value, got the option '--seed' (see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"ppo"}),
            "unexpected argument 'ppo'; every input is an option (--name value) "
            "(see 'uavmarl train --help')");
  EXPECT_EQ(parse_error({"--seed", "1", "--", "x"}).rfind("unexpected argument 'x'", 0), 0u);
  EXPECT_NE(parse_error({"--overwrite=yes"}).find("--overwrite"), std::string::npos);
}

TEST(ParseCommandLine, BadValuesNameKeyAndCommandLine) {
  EXPECT_EQ(parse_error({"--fleet", "0"}),
            "fleet.size: '0' is out of range (origin: command line); allowed: integer >= 1");
  EXPECT_EQ(parse_error({"--train.env_steps", "2.5"}),
            "train.env_steps: '2.5' is not a whole number (origin: command line); allowed: "
            "count >= 1 (e.g. 2000000, 2e6, 2M, 500k)");
  EXPECT_EQ(parse_error({"--comm.relay", "maybe"}),
            "comm.relay: 'maybe' is not a bool (origin: command line); allowed: true/false, "
            "yes/no, on/off, 1/0");
}

TEST(ParseCommandLine, BadPresetOrFileIsAUsageError) {
  EXPECT_EQ(parse_error({"--preset", "paper"}).rfind("unknown preset 'paper'", 0), 0u);
  EXPECT_EQ(parse_error({"--config", "/no/such/file.ini"}),
            "config file '/no/such/file.ini' not found");
  const ScratchDir dir;
  const std::string bad = dir.write("bad.ini", "[fleet]\nsize = 3\nsise = 4\n");
  EXPECT_EQ(parse_error({"--config", bad}),
            "unknown key 'fleet.sise' (origin: " + bad + ":3); did you mean fleet.size?");
}

TEST(ParseCommandLine, HelpWinsOverEverythingElse) {
  const auto parsed = parse({"--fleet", "0", "--bogus", "-h"});
  EXPECT_TRUE(parsed.help);
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_EQ(parsed.config, config::Config(full_schema()));
}

TEST(ParseCommandLine, ExtraOptionsMustNotReuseNames) {
  const CommandOptions clash = {{{"seed", "clashes with the alias of run.seed"}}, {}};
  EXPECT_THROW(parse({}, clash), std::invalid_argument);
  const CommandOptions common = {{}, {{"config", "FILE", "clashes with a common option"}}};
  EXPECT_THROW(parse({}, common), std::invalid_argument);
}

TEST(HelpText, ListsKeysWithDefaultUnitAndHelpBySection) {
  const std::string help = help_text(full_schema(), "train", {}, kTrainOptions);
  EXPECT_NE(help.find("Usage: uavmarl train [options]"), std::string::npos);
  EXPECT_NE(help.find("--config FILE"), std::string::npos);
  EXPECT_NE(help.find("paper-table"), std::string::npos);
  EXPECT_NE(help.find("--overwrite"), std::string::npos);
  EXPECT_NE(help.find("--axis KEY=VALUES"), std::string::npos);
  EXPECT_NE(help.find("\n[fleet]\n  --fleet.size, --fleet INTEGER\n        Fleet size N [UAVs]; "
                      "integer >= 1; default 8\n"),
            std::string::npos);
  EXPECT_NE(help.find("--tasks.arrival_rate, --arrival-rate REAL"), std::string::npos);
  EXPECT_NE(help.find("--comm.relay [BOOL]"), std::string::npos);
  EXPECT_LT(help.find("\n[run]\n"), help.find("\n[grid]\n"));

  const std::string only_fleet = help_text(full_schema(), "train", {"fleet"});
  EXPECT_NE(only_fleet.find("[fleet]"), std::string::npos);
  EXPECT_EQ(only_fleet.find("[grid]"), std::string::npos);
}

TEST(PluginPaths, FindsPluginsBeforeTheSchemaIsComplete) {
  EXPECT_EQ(plugin_paths({"--ppo.lr", "1e-3", "--plugin", "a.so", "--seed", "3", "--plugin=b.so",
                          "--", "--plugin", "c.so"}),
            (std::vector<std::string>{"a.so", "b.so"}));
}

}  // namespace
}  // namespace uavmarl::cli
