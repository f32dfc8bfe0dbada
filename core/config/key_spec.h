// One configuration key, declared once: its name, type, default, unit, help and validation.
// Every key is spelled `section.key` (INI: `[section]` then `key = value`; command line:
// `--section.key value`), so a parameter is data (README.md#layout): the
// same declaration gives the INI key, the command-line option, the help line and the check.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace uavmarl::config {

// integer: a plain whole number that fits an int (`8`, `-3`).
// count: a whole number that may be large, with suffixes (`2000000`, `2e6`, `2M`, `500k`).
// real: a finite floating-point number. bool: true/false, yes/no, on/off, 1/0.
// string: any text. choice: one of a fixed list of words.
enum class KeyType { kInteger, kCount, kReal, kBool, kString, kChoice };

// A resolved value: int64 for integer and count, double for real, bool, and string for
// string and choice.
using Value = std::variant<std::int64_t, double, bool, std::string>;

struct KeySpec {
  std::string name;  // "fleet.size"
  KeyType type = KeyType::kString;
  Value default_value;
  std::string unit;  // "m", "steps", "Wh", ...; empty when dimensionless
  std::string help;
  std::optional<double> min_value;   // numbers only; inclusive unless min_exclusive
  std::optional<double> max_value;   // numbers only; inclusive
  bool min_exclusive = false;        // e.g. a speed must be > 0
  std::vector<std::string> choices;  // choice only
  std::string alias;                 // short command-line name ("fleet"); empty if none

  // Chainable refinements, so a declaration reads as one expression.
  KeySpec& at_least(double min);
  KeySpec& above(double exclusive_min);
  KeySpec& at_most(double max);
  KeySpec& in_range(double min, double max);
  KeySpec& with_alias(std::string short_name);

  std::string section() const;    // "fleet"
  std::string leaf_name() const;  // "size"
};

KeySpec integer_key(std::string name, std::int64_t default_value, std::string unit,
                    std::string help);
KeySpec count_key(std::string name, std::int64_t default_value, std::string unit, std::string help);
KeySpec real_key(std::string name, double default_value, std::string unit, std::string help);
KeySpec bool_key(std::string name, bool default_value, std::string help);
KeySpec string_key(std::string name, std::string default_value, std::string help);
KeySpec choice_key(std::string name, std::string default_value, std::vector<std::string> choices,
                   std::string help);

// "integer", "count", "real", "bool", "string", "choice".
const char* key_type_name(KeyType type);

// The constraint alone, for INI comments: "integer >= 1", "real in [0, 1]", "one of: a, b";
// empty for bool and string keys, which every spelling of their type satisfies.
std::string describe_constraint(const KeySpec& spec);

// What a value must look like, for error messages and help: "integer >= 1",
// "real in [0, 1]", "real > 0", "one of: a, b", "count >= 1 (e.g. 2000000, 2e6, 2M, 500k)".
std::string describe_allowed(const KeySpec& spec);

}  // namespace uavmarl::config
