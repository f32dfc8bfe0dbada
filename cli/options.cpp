#include "cli/options.h"

#include <algorithm>
#include <boost/make_shared.hpp>
#include <boost/program_options.hpp>
#include <map>
#include <stdexcept>
#include <utility>

#include "core/config/close_matches.h"
#include "core/config/ini_source.h"
#include "core/config/presets.h"
#include "core/config/shell_words.h"
#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl::cli {
namespace po = boost::program_options;
namespace {

constexpr std::string_view kProgramName = "uavmarl";
constexpr int kHelpNameWidth = 24;

enum class OptionKind { kConfig, kPreset, kPlugin, kHelp, kSwitch, kValue, kKey };

// What an option name (long form, without dashes) stands for.
struct OptionTarget {
  OptionKind kind;
  std::string name;  // the key's full name for kKey, else the option's name
  bool repeatable = true;
};

// The Program_options description of a command and what each of its names means.
struct OptionTable {
  po::options_description description;
  std::map<std::string, OptionTarget, std::less<>> targets;

  void add(const std::string& name, OptionTarget target, const po::value_semantic* semantic) {
    if (!targets.emplace(name, std::move(target)).second) {
      delete semantic;
      throw std::invalid_argument("command-line option '--" + name + "' is declared twice");
    }
    description.add(boost::make_shared<po::option_description>(name.c_str(), semantic));
  }
  void add_flag(const std::string& name, OptionTarget target) {
    add(name, std::move(target), new po::untyped_value(true));
  }
};

po::value_semantic* text_value() { return po::value<std::string>(); }

// A bool key given alone (`--quiet`) means true.
po::value_semantic* bool_value() { return po::value<std::string>()->implicit_value("true"); }

void add_common_options(OptionTable& table) {
  table.add("config", {OptionKind::kConfig, "config"}, text_value());
  table.add("preset", {OptionKind::kPreset, "preset"}, text_value());
  table.add("plugin", {OptionKind::kPlugin, "plugin"}, text_value());
  // "help,h": Program_options reports -h under the long name.
  table.targets.emplace("help", OptionTarget{OptionKind::kHelp, "help"});
  table.description.add(
      boost::make_shared<po::option_description>("help,h", new po::untyped_value(true)));
}

void add_command_options(OptionTable& table, const CommandOptions& extra) {
  for (const auto& option : extra.switches) {
    table.add_flag(option.name, {OptionKind::kSwitch, option.name});
  }
  for (const auto& option : extra.values) {
    table.add(option.name, {OptionKind::kValue, option.name, option.repeatable}, text_value());
  }
}

void add_key_options(OptionTable& table, const config::Schema& schema) {
  for (const auto& spec : schema.keys()) {
    const bool is_bool = spec.type == config::KeyType::kBool;
    table.add(spec.name, {OptionKind::kKey, spec.name}, is_bool ? bool_value() : text_value());
    if (!spec.alias.empty()) {
      table.add(spec.alias, {OptionKind::kKey, spec.name}, is_bool ? bool_value() : text_value());
    }
  }
}

OptionTable build_option_table(const config::Schema& schema, const CommandOptions& extra) {
  OptionTable table;
  add_common_options(table);
  add_command_options(table, extra);
  add_key_options(table, schema);
  return table;
}

std::string help_hint(std::string_view command) {
  return " (see '" + std::string(kProgramName) + " " + std::string(command) + " --help')";
}

std::string unknown_option_message(std::string_view option, const OptionTable& table,
                                   std::string_view command) {
  std::string bare(option);
  bare.erase(0, bare.find_first_not_of('-'));
  bare = bare.substr(0, bare.find('='));
  std::vector<std::string> names;
  for (const auto& [name, target] : table.targets) names.push_back(name);
  std::string message = "unknown option '" + std::string(option) + "'";
  auto matches = config::close_matches(bare, names);
  for (auto& match : matches) match = "--" + match;
  if (!matches.empty()) message += "; did you mean " + config::join_alternatives(matches) + "?";
  return message + help_hint(command);
}

po::parsed_options run_parser(const OptionTable& table, const std::vector<std::string>& args,
                              std::string_view command) {
  namespace style = po::command_line_style;
  // No abbreviations: `--fle` must not start meaning something else when a key is added.
  const int parser_style = style::default_style & ~style::allow_guessing;
  try {
    return po::command_line_parser(args).options(table.description).style(parser_style).run();
  } catch (const po::unknown_option& error) {
    throw UsageError(unknown_option_message(error.get_option_name(), table, command));
  } catch (const po::error& error) {
    throw UsageError(std::string(error.what()) + help_hint(command));
  }
}

bool wants_help(const std::vector<std::string>& args) {
  for (const auto& arg : args) {
    if (arg == "--") return false;
    if (arg == "--help" || arg == "-h") return true;
  }
  return false;
}

// One option as given: what it stands for and its text ("true" for a bare bool key).
struct GivenOption {
  const OptionTarget* target;
  std::string spelling;  // "--fleet"
  std::string text;
};

// Program_options takes the next word as the value even when it is an option, so
// `--out --seed 3` would make "--seed" the file name; refuse that.
void check_value_is_not_an_option(const GivenOption& given, const OptionTable& table,
                                  std::string_view command) {
  if (given.text.rfind("--", 0) != 0) return;
  const std::string name = given.text.substr(2, given.text.find('=') - 2);
  if (table.targets.count(name) == 0) return;
  throw UsageError("option '" + given.spelling + "' needs a value, got the option '" + given.text +
                   "'" + help_hint(command));
}

std::vector<GivenOption> given_options(const po::parsed_options& parsed, const OptionTable& table,
                                       std::string_view command) {
  std::vector<GivenOption> given;
  for (const po::option& option : parsed.options) {
    if (option.position_key >= 0 || option.string_key.empty()) {
      const std::string word = option.original_tokens.empty() ? "" : option.original_tokens[0];
      throw UsageError("unexpected argument '" + word + "'; every input is an option " +
                       "(--name value)" + help_hint(command));
    }
    const OptionTarget& target = table.targets.at(option.string_key);
    GivenOption one{&target, "--" + option.string_key,
                    option.value.empty() ? "true" : option.value.front()};
    check_value_is_not_an_option(one, table, command);
    given.push_back(std::move(one));
  }
  return given;
}

// The command-line settings of keys, in order, with the spelling each was given under.
struct KeySettings {
  std::vector<std::pair<std::string, std::string>> values;   // key, text
  std::map<std::string, std::string, std::less<>> spelling;  // key -> "--fleet"

  // A key may be set once on the command line, under its name or its alias: a second
  // setting (`--seed 1 --seed 2`, `--fleet 4 --fleet.size 6`) is refused, not won by the last.
  void add(const GivenOption& given, std::string_view command) {
    const std::string& key = given.target->name;
    if (const auto it = spelling.find(key); it != spelling.end()) {
      const std::string as = it->second == given.spelling
                                 ? ""
                                 : " (as '" + it->second + "' and '" + given.spelling + "')";
      throw UsageError("option '--" + key + "' is given twice" + as + help_hint(command));
    }
    spelling.emplace(key, given.spelling);
    values.emplace_back(key, given.text);
  }
};

void collect(ParsedCommandLine& result, const GivenOption& given, KeySettings& key_settings,
             std::string_view command) {
  const OptionTarget& target = *given.target;
  switch (target.kind) {
    case OptionKind::kConfig:
      result.config_files.push_back(given.text);
      break;
    case OptionKind::kPreset:
      result.presets.push_back(given.text);
      break;
    case OptionKind::kPlugin:
      result.plugins.push_back(given.text);
      break;
    case OptionKind::kHelp:
      result.help = true;
      break;
    case OptionKind::kSwitch:
      result.switches.insert(target.name);
      break;
    case OptionKind::kValue: {
      auto& values = result.values[target.name];
      if (!target.repeatable && !values.empty()) {
        throw UsageError("option '--" + target.name + "' is given twice" + help_hint(command));
      }
      values.push_back(given.text);
      break;
    }
    case OptionKind::kKey:
      key_settings.add(given, command);
      break;
  }
}

void apply_layers(ParsedCommandLine& result, const KeySettings& key_settings) {
  for (const auto& preset : result.presets) config::apply_preset(result.config, preset);
  for (const auto& file : result.config_files) config::apply_ini_file(result.config, file);
  for (const auto& [key, text] : key_settings.values) {
    result.config.set(key, text, config::kCommandLineOrigin);
  }
}

std::string full_command_line(std::string_view command, const std::vector<std::string>& args) {
  std::vector<std::string> words = {std::string(kProgramName), std::string(command)};
  words.insert(words.end(), args.begin(), args.end());
  return config::join_shell_words(words);
}

}  // namespace

std::optional<std::string> ParsedCommandLine::value(std::string_view name) const {
  const auto it = values.find(name);
  if (it == values.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

ParsedCommandLine parse_command_line(const config::Schema& schema, std::string_view command,
                                     const std::vector<std::string>& args,
                                     const CommandOptions& extra) {
  const OptionTable table = build_option_table(schema, extra);
  ParsedCommandLine result(config::Config{schema});
  result.command_line = full_command_line(command, args);
  if (wants_help(args)) {
    result.help = true;
    return result;
  }
  const po::parsed_options parsed = run_parser(table, args, command);
  KeySettings key_settings;
  for (const GivenOption& given : given_options(parsed, table, command)) {
    collect(result, given, key_settings, command);
  }
  apply_layers(result, key_settings);
  return result;
}

std::vector<std::string> plugin_paths(const std::vector<std::string>& args) {
  constexpr std::string_view kPlugin = "--plugin";
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--") break;
    if (arg == kPlugin && i + 1 < args.size()) {
      paths.push_back(args[++i]);
    } else if (arg.substr(0, kPlugin.size() + 1) == "--plugin=") {
      paths.emplace_back(arg.substr(kPlugin.size() + 1));
    }
  }
  return paths;
}

namespace {

// "  --config FILE           help", the name column padded.
std::string option_line(const std::string& names, const std::string& help) {
  std::string line = "  " + names;
  if (line.size() + 2 > kHelpNameWidth) {
    line += "\n" + std::string(kHelpNameWidth, ' ');
  } else {
    line.resize(kHelpNameWidth, ' ');
  }
  return line + help + "\n";
}

std::string value_placeholder(const config::KeySpec& spec) {
  switch (spec.type) {
    case config::KeyType::kInteger:
      return "INTEGER";
    case config::KeyType::kCount:
      return "COUNT";
    case config::KeyType::kReal:
      return "REAL";
    case config::KeyType::kBool:
      return "[BOOL]";
    case config::KeyType::kString:
      return "TEXT";
    case config::KeyType::kChoice:
      return config::join_words(spec.choices, "|");
  }
  return "VALUE";
}

// "  --fleet.size, --fleet INTEGER\n        Fleet size N [UAVs]; integer >= 1; default 8\n".
std::string key_help(const config::KeySpec& spec) {
  std::string names = "--" + spec.name;
  if (!spec.alias.empty()) names += ", --" + spec.alias;
  std::string detail = spec.help;
  if (!spec.unit.empty()) detail += " [" + spec.unit + "]";
  std::string default_text = config::format_value(spec.default_value, spec.type);
  if (spec.type == config::KeyType::kString) default_text = "\"" + default_text + "\"";
  detail += "; " + config::describe_allowed(spec) + "; default " + default_text;
  return "  " + names + " " + value_placeholder(spec) + "\n        " + detail + "\n";
}

std::string preset_list() {
  std::string text;
  for (const auto& preset : config::known_presets()) {
    if (!text.empty()) text += ", ";
    text += std::string(preset.name) + " (" + std::string(preset.description) + ")";
  }
  return text;
}

std::string common_help() {
  return "Common options:\n" +
         option_line("--config FILE", "INI file of keys; repeatable, later files win") +
         option_line("--preset NAME",
                     "Built-in configuration, applied before --config files: " + preset_list()) +
         option_line("--plugin PATH", "Shared library to load; repeatable") +
         option_line("-h, --help", "Print this help");
}

std::string command_help(const CommandOptions& extra) {
  if (extra.switches.empty() && extra.values.empty()) return "";
  std::string text = "\nCommand options:\n";
  for (const auto& option : extra.switches) text += option_line("--" + option.name, option.help);
  for (const auto& option : extra.values) {
    text += option_line("--" + option.name + " " + option.value_name,
                        option.help + (option.repeatable ? "; repeatable" : ""));
  }
  return text;
}

std::string keys_help(const config::Schema& schema, const std::vector<std::string>& sections) {
  std::string text;
  for (const auto& section : schema.sections()) {
    const bool shown =
        sections.empty() || std::find(sections.begin(), sections.end(), section) != sections.end();
    if (!shown) continue;
    text += "\n[" + section + "]\n";
    for (const auto& spec : schema.keys()) {
      if (spec.section() == section) text += key_help(spec);
    }
  }
  return text;
}

}  // namespace

std::string help_text(const config::Schema& schema, std::string_view command,
                      const std::vector<std::string>& sections, const CommandOptions& extra) {
  std::string text = "Usage: " + std::string(kProgramName) + " " + std::string(command) +
                     " [options]\n\n" +
                     "Every key can be given as --section.key VALUE or in an INI file "
                     "([section] then key = value).\n"
                     "Precedence: defaults < --preset < --config files in order < options.\n\n";
  text += common_help();
  text += command_help(extra);
  text += keys_help(schema, sections);
  return text;
}

}  // namespace uavmarl::cli
