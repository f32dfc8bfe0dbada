#include "core/config/key_spec.h"

#include <utility>

#include "core/config/close_matches.h"
#include "core/config/value_text.h"

namespace uavmarl::config {

KeySpec& KeySpec::at_least(double min) {
  min_value = min;
  min_exclusive = false;
  return *this;
}

KeySpec& KeySpec::above(double exclusive_min) {
  min_value = exclusive_min;
  min_exclusive = true;
  return *this;
}

KeySpec& KeySpec::at_most(double max) {
  max_value = max;
  return *this;
}

KeySpec& KeySpec::in_range(double min, double max) {
  at_least(min);
  return at_most(max);
}

KeySpec& KeySpec::with_alias(std::string short_name) {
  alias = std::move(short_name);
  return *this;
}

std::string KeySpec::section() const { return name.substr(0, name.find('.')); }

std::string KeySpec::leaf_name() const {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

namespace {

KeySpec make_key(std::string name, KeyType type, Value default_value, std::string unit,
                 std::string help) {
  KeySpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.default_value = std::move(default_value);
  spec.unit = std::move(unit);
  spec.help = std::move(help);
  return spec;
}

}  // namespace

KeySpec integer_key(std::string name, std::int64_t default_value, std::string unit,
                    std::string help) {
  return make_key(std::move(name), KeyType::kInteger, default_value, std::move(unit),
                  std::move(help));
}

KeySpec count_key(std::string name, std::int64_t default_value, std::string unit,
                  std::string help) {
  return make_key(std::move(name), KeyType::kCount, default_value, std::move(unit),
                  std::move(help));
}

KeySpec real_key(std::string name, double default_value, std::string unit, std::string help) {
  return make_key(std::move(name), KeyType::kReal, default_value, std::move(unit), std::move(help));
}

KeySpec bool_key(std::string name, bool default_value, std::string help) {
  return make_key(std::move(name), KeyType::kBool, default_value, "", std::move(help));
}

KeySpec string_key(std::string name, std::string default_value, std::string help) {
  return make_key(std::move(name), KeyType::kString, std::move(default_value), "", std::move(help));
}

KeySpec choice_key(std::string name, std::string default_value, std::vector<std::string> choices,
                   std::string help) {
  KeySpec spec =
      make_key(std::move(name), KeyType::kChoice, std::move(default_value), "", std::move(help));
  spec.choices = std::move(choices);
  return spec;
}

const char* key_type_name(KeyType type) {
  switch (type) {
    case KeyType::kInteger:
      return "integer";
    case KeyType::kCount:
      return "count";
    case KeyType::kReal:
      return "real";
    case KeyType::kBool:
      return "bool";
    case KeyType::kString:
      return "string";
    case KeyType::kChoice:
      return "choice";
  }
  return "unknown";
}

namespace {

// "integer >= 1", "real in [0, 1]", "real > 0", "integer <= 5", or just "integer".
std::string describe_bounds(const KeySpec& spec) {
  std::string text = key_type_name(spec.type);
  const auto& lo = spec.min_value;
  const auto& hi = spec.max_value;
  if (lo && hi && !spec.min_exclusive) {
    return text + " in [" + format_real(*lo) + ", " + format_real(*hi) + "]";
  }
  if (lo) text += (spec.min_exclusive ? " > " : " >= ") + format_real(*lo);
  if (lo && hi) text += " and";
  if (hi) text += " <= " + format_real(*hi);
  return text;
}

}  // namespace

std::string describe_constraint(const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::kInteger:
    case KeyType::kCount:
    case KeyType::kReal:
      return describe_bounds(spec);
    case KeyType::kChoice:
      return "one of: " + join_words(spec.choices);
    case KeyType::kBool:
    case KeyType::kString:
      return "";
  }
  return "";
}

std::string describe_allowed(const KeySpec& spec) {
  switch (spec.type) {
    case KeyType::kCount:
      return describe_bounds(spec) + " (e.g. 2000000, 2e6, 2M, 500k)";
    case KeyType::kBool:
      return "true/false, yes/no, on/off, 1/0";
    case KeyType::kString:
      return "any text";
    default:
      return describe_constraint(spec);
  }
}

}  // namespace uavmarl::config
