#include "core/config/config.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/config/ini.h"
#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl::config {

Config::Config(Schema schema) : schema_(std::make_shared<const Schema>(std::move(schema))) {
  values_.reserve(schema_->size());
  for (const auto& spec : schema_->keys()) values_.push_back(spec.default_value);
  origins_.assign(schema_->size(), std::string(kDefaultOrigin));
}

void Config::set(std::string_view key, std::string_view text, std::string_view origin) {
  const auto index = schema_->index_of(key);
  if (!index) {
    throw UsageError("unknown key '" + std::string(key) + "' (origin: " + std::string(origin) +
                     ")" + schema_->suggest_for_unknown(key));
  }
  values_[*index] = parse_value(spec_at(*index), text, origin);
  origins_[*index] = std::string(origin);
}

std::size_t Config::checked_index(std::string_view key) const {
  const auto index = schema_->index_of(key);
  if (!index) throw std::invalid_argument("config has no key '" + std::string(key) + "'");
  return *index;
}

std::size_t Config::typed_index(std::string_view key, std::initializer_list<KeyType> types) const {
  const std::size_t index = checked_index(key);
  const KeyType type = spec_at(index).type;
  if (std::find(types.begin(), types.end(), type) == types.end()) {
    throw std::invalid_argument("config key '" + std::string(key) + "' is a " +
                                key_type_name(type) + ", read with the wrong getter");
  }
  return index;
}

int Config::get_int(std::string_view key) const {
  const auto number =
      std::get<std::int64_t>(values_[typed_index(key, {KeyType::kInteger, KeyType::kCount})]);
  if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("config key '" + std::string(key) + "' does not fit an int");
  }
  return static_cast<int>(number);
}

std::int64_t Config::get_count(std::string_view key) const {
  return std::get<std::int64_t>(values_[typed_index(key, {KeyType::kInteger, KeyType::kCount})]);
}

double Config::get_real(std::string_view key) const {
  const Value& value =
      values_[typed_index(key, {KeyType::kReal, KeyType::kInteger, KeyType::kCount})];
  if (const auto* number = std::get_if<std::int64_t>(&value)) return static_cast<double>(*number);
  return std::get<double>(value);
}

bool Config::get_bool(std::string_view key) const {
  return std::get<bool>(values_[typed_index(key, {KeyType::kBool})]);
}

const std::string& Config::get_string(std::string_view key) const {
  return std::get<std::string>(values_[typed_index(key, {KeyType::kString, KeyType::kChoice})]);
}

const Value& Config::value(std::string_view key) const { return values_[checked_index(key)]; }

std::string Config::get_text(std::string_view key) const {
  const std::size_t index = checked_index(key);
  return format_value(values_[index], spec_at(index).type);
}

const std::string& Config::origin(std::string_view key) const {
  return origins_[checked_index(key)];
}

namespace {

// "# Fleet size N [UAVs]; integer >= 1" for one key.
std::string comment_line(const KeySpec& spec) {
  std::string line = "# " + spec.help;
  std::replace(line.begin(), line.end(), '\n', ' ');
  if (!spec.unit.empty()) line += " [" + spec.unit + "]";
  const std::string constraint = describe_constraint(spec);
  if (!constraint.empty()) line += "; " + constraint;
  return line + "\n";
}

// "size = 8", or "out =" for an empty value (no trailing blank).
std::string assignment_line(const KeySpec& spec, const Value& value) {
  const std::string text = quote_ini_value(format_value(value, spec.type));
  return spec.leaf_name() + (text.empty() ? " =" : " = " + text) + "\n";
}

}  // namespace

std::string Config::to_ini(bool with_comments) const {
  std::string text;
  for (const std::string& section : schema_->sections()) {
    text += (text.empty() ? "[" : "\n[") + section + "]\n";
    for (std::size_t i = 0; i < values_.size(); ++i) {
      const KeySpec& spec = spec_at(i);
      if (spec.section() != section) continue;
      if (with_comments) text += comment_line(spec);
      text += assignment_line(spec, values_[i]);
    }
  }
  return text;
}

bool operator==(const Config& a, const Config& b) {
  return a.schema_->key_names() == b.schema_->key_names() && a.values_ == b.values_;
}

}  // namespace uavmarl::config
