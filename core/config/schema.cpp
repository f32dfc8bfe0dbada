#include "core/config/schema.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/config/close_matches.h"
#include "core/config/value_text.h"

namespace uavmarl::config {
namespace {

bool is_name_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }

bool is_word(std::string_view word, bool allow_dash) {
  if (word.empty()) return false;
  for (char c : word) {
    if (!is_name_char(c) && !(allow_dash && c == '-')) return false;
  }
  return true;
}

bool is_key_name(std::string_view name) {
  const auto dot = name.find('.');
  return dot != std::string_view::npos && is_word(name.substr(0, dot), false) &&
         is_word(name.substr(dot + 1), false);
}

[[noreturn]] void reject(const KeySpec& spec, const std::string& why) {
  throw std::invalid_argument("config key '" + spec.name + "': " + why);
}

void check_declaration(const KeySpec& spec) {
  if (!is_key_name(spec.name)) reject(spec, "a name must be section.key in [a-z0-9_]");
  if (!spec.alias.empty() && !is_word(spec.alias, true)) {
    reject(spec, "alias '" + spec.alias + "' must be a word in [a-z0-9_-]");
  }
  if (spec.type == KeyType::kChoice && spec.choices.empty()) reject(spec, "no choices");
  const std::string problem = value_problem(spec, spec.default_value);
  if (!problem.empty()) reject(spec, "its default " + problem);
}

}  // namespace

void Schema::add(KeySpec spec) {
  check_declaration(spec);
  if (index_by_name_.count(spec.name) || index_by_alias_.count(spec.name)) {
    reject(spec, "declared twice");
  }
  if (!spec.alias.empty() &&
      (index_by_alias_.count(spec.alias) || index_by_name_.count(spec.alias))) {
    reject(spec, "alias '" + spec.alias + "' is already taken");
  }
  const std::size_t index = keys_.size();
  index_by_name_.emplace(spec.name, index);
  if (!spec.alias.empty()) index_by_alias_.emplace(spec.alias, index);
  keys_.push_back(std::move(spec));
}

std::optional<std::size_t> Schema::index_of(std::string_view name) const {
  const auto it = index_by_name_.find(name);
  if (it == index_by_name_.end()) return std::nullopt;
  return it->second;
}

const KeySpec* Schema::find(std::string_view name) const {
  const auto index = index_of(name);
  return index ? &keys_[*index] : nullptr;
}

const KeySpec* Schema::find_alias(std::string_view alias) const {
  const auto it = index_by_alias_.find(alias);
  return it == index_by_alias_.end() ? nullptr : &keys_[it->second];
}

std::vector<std::string> Schema::sections() const {
  std::vector<std::string> names;
  for (const auto& spec : keys_) {
    std::string section = spec.section();
    if (names.empty() || std::find(names.begin(), names.end(), section) == names.end()) {
      names.push_back(std::move(section));
    }
  }
  return names;
}

std::vector<std::string> Schema::section_keys(std::string_view section) const {
  std::vector<std::string> names;
  for (const auto& spec : keys_) {
    if (spec.section() == section) names.push_back(spec.name);
  }
  return names;
}

std::vector<std::string> Schema::key_names() const {
  std::vector<std::string> names;
  names.reserve(keys_.size());
  for (const auto& spec : keys_) names.push_back(spec.name);
  return names;
}

std::string Schema::suggest_for_unknown(std::string_view name) const {
  const auto matches = close_matches(name, key_names());
  if (!matches.empty()) return "; did you mean " + join_alternatives(matches) + "?";
  const std::string section(name.substr(0, name.find('.')));
  const auto in_section = section_keys(section);
  if (!in_section.empty()) {
    return "; keys in [" + section + "]: " + join_words(in_section);
  }
  return "; known sections: " + join_words(sections());
}

}  // namespace uavmarl::config
