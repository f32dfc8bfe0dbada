// The set of keys a command understands, in declaration order. Components add their keys
// with functions like declare_env_keys(Schema&) and declare_run_keys(Schema&); algorithms
// and plug-ins add theirs (ppo.*) at run time, so the schema is open until a Config is made.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/key_spec.h"

namespace uavmarl::config {

class Schema {
 public:
  // Adds a key. Throws std::invalid_argument for a name that is not `section.key` (lower
  // case letters, digits, '_'), a duplicate name or alias, or a default that its own
  // validation refuses: all programming errors in a declaration.
  void add(KeySpec spec);

  const std::vector<KeySpec>& keys() const { return keys_; }
  std::size_t size() const { return keys_.size(); }
  bool contains(std::string_view name) const { return index_of(name).has_value(); }
  std::optional<std::size_t> index_of(std::string_view name) const;
  // The key with this full name, or nullptr.
  const KeySpec* find(std::string_view name) const;
  // The key with this short command-line alias, or nullptr.
  const KeySpec* find_alias(std::string_view alias) const;

  // Section names in the order their first key was declared.
  std::vector<std::string> sections() const;
  // Full names of the keys of one section, in declaration order.
  std::vector<std::string> section_keys(std::string_view section) const;
  std::vector<std::string> key_names() const;

  // The end of an "unknown key" message: "; did you mean fleet.size?", or else the keys of
  // the section it names, or else the known sections.
  std::string suggest_for_unknown(std::string_view name) const;

 private:
  std::vector<KeySpec> keys_;
  std::map<std::string, std::size_t, std::less<>> index_by_name_;
  std::map<std::string, std::size_t, std::less<>> index_by_alias_;
};

}  // namespace uavmarl::config
