// The command line of a subcommand, parsed with Boost.Program_options into a Config.
// Every key of the schema is an option `--section.key VALUE` (and `--alias VALUE` where it
// declares one); a bool key may be given alone (`--quiet`) for true. Common to every
// command: --config FILE (repeatable), --preset NAME (repeatable), --plugin PATH
// (repeatable), -h/--help. A command adds its own switches (--overwrite) and value options
// (--checkpoint FILE) through CommandOptions.
//
// Precedence, lowest first: key defaults, presets (in the order given), --config files (in
// the order given), key options (in the order given; a key given twice takes the last).
//
// A subcommand (cli/train.cpp, say) does:
//   config::Schema schema;
//   config::declare_run_keys(schema);
//   declare_env_keys(schema);          // and the algorithms' keys
//   auto parsed = cli::parse_command_line(schema, "train", args, {.switches = {...}});
//   if (parsed.help) { std::cout << cli::help_text(schema, "train", {}, extra); return 0; }
//   const EnvConfig env = env_config_from(parsed.config);
// Plug-ins (--plugin) may declare keys, so load them first: plugin_paths(args) finds them
// before the schema is complete.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl::cli {

struct SwitchOption {
  std::string name;  // "overwrite" for --overwrite
  std::string help;
};

struct ValueOption {
  std::string name;        // "checkpoint" for --checkpoint FILE
  std::string value_name;  // "FILE", for the help text
  std::string help;
  bool repeatable = false;  // else given twice is an error
};

// Options of one command beyond the schema's keys and the common options.
struct CommandOptions {
  std::vector<SwitchOption> switches;
  std::vector<ValueOption> values;
};

struct ParsedCommandLine {
  explicit ParsedCommandLine(config::Config resolved) : config(std::move(resolved)) {}

  config::Config config;
  bool help = false;  // -h/--help was given; nothing else was applied then
  std::vector<std::string> presets;
  std::vector<std::string> config_files;
  std::vector<std::string> plugins;
  std::set<std::string, std::less<>> switches;                          // those given
  std::map<std::string, std::vector<std::string>, std::less<>> values;  // in order given
  // "uavmarl train --fleet 8 --out 'my dir/x.h5'": the words, shell-quoted, for results.
  std::string command_line;

  bool has_switch(std::string_view name) const { return switches.count(name) > 0; }
  // The (last) value of a command value option, if it was given.
  std::optional<std::string> value(std::string_view name) const;
};

// Parses `args` (the words after the command name). Throws UsageError for an unknown option
// (with close matches), a missing value, a positional argument, a bad value of a key (naming
// the key, "command line" and what is allowed), or a bad preset or --config file.
// Throws std::invalid_argument when `extra` reuses a name of the schema or a common option.
ParsedCommandLine parse_command_line(const config::Schema& schema, std::string_view command,
                                     const std::vector<std::string>& args,
                                     const CommandOptions& extra = {});

// The help of a command: usage, common and command options, then every key (of `sections`
// only, if not empty) grouped by section, with its aliases, type, default, unit and help.
std::string help_text(const config::Schema& schema, std::string_view command,
                      const std::vector<std::string>& sections = {},
                      const CommandOptions& extra = {});

// The --plugin paths of `args`, found before the schema is complete (plug-ins may declare
// keys). Does not validate anything else.
std::vector<std::string> plugin_paths(const std::vector<std::string>& args);

}  // namespace uavmarl::cli
