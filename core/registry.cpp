#include "core/registry.h"

#include "core/env/env_keys.h"
#include "core/error.h"

namespace uavmarl {
namespace {

// Both tables behave alike: reject empty and duplicate names, answer an unknown name with
// the valid ones.
template <class Entry>
void add_entry(std::map<std::string, Entry>& table, Entry entry, const std::string& origin,
               const char* kind) {
  if (entry.name.empty()) throw UsageError(origin + ": registers " + kind + " with no name");
  const auto existing = table.find(entry.name);
  if (existing != table.end()) {
    throw UsageError(std::string(kind) + " '" + entry.name + "' from " + origin +
                     " is already registered by " + existing->second.origin);
  }
  entry.origin = origin;
  const std::string name = entry.name;
  table.emplace(name, std::move(entry));
}

template <class Entry>
std::string names_of(const std::map<std::string, Entry>& table) {
  std::string names;
  for (const auto& [name, entry] : table) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "(none registered)" : names;
}

template <class Entry>
const Entry& find_entry(const std::map<std::string, Entry>& table, const std::string& name,
                        const char* kind, const char* plural) {
  const auto it = table.find(name);
  if (it == table.end()) {
    throw UsageError(std::string("unknown ") + kind + " '" + name + "'; available " + plural +
                     " are: " + names_of(table));
  }
  return it->second;
}

template <class Entry>
std::vector<const Entry*> entries_of(const std::map<std::string, Entry>& table) {
  std::vector<const Entry*> entries;
  for (const auto& [name, entry] : table) entries.push_back(&entry);
  return entries;
}

// An algorithm's keys all lie in its own section, which must not be one the product's
// commands own: a key then means one thing in every stored configuration.
void check_key_section(const AlgorithmEntry& entry, const std::string& origin) {
  const std::string who = "algorithm '" + entry.name + "' from " + origin;
  if (!entry.declare_keys) return;
  if (entry.key_section.empty()) throw UsageError(who + " declares keys but names no key section");
  static const std::vector<std::string> taken = [] {  // built once, not per registration
    std::vector<std::string> sections = {"run", "eval", "train", "bench", "sweep", "serve", "nn"};
    config::Schema env_keys;
    declare_env_keys(env_keys);
    for (const std::string& section : env_keys.sections()) sections.push_back(section);
    return sections;
  }();
  for (const std::string& section : taken) {
    if (entry.key_section == section) {
      throw UsageError(who + " takes the section '" + entry.key_section +
                       "', which uavmarl's own keys use");
    }
  }
  config::Schema schema;
  entry.declare_keys(schema);
  const std::string prefix = entry.key_section + ".";
  for (const config::KeySpec& spec : schema.keys()) {
    if (!spec.name.starts_with(prefix)) {
      throw UsageError(who + " declares '" + spec.name + "' outside its key section '" +
                       entry.key_section + "'");
    }
  }
}

}  // namespace

void Registry::add_algorithm(AlgorithmEntry entry) {
  check_key_section(entry, current_origin_);
  add_entry(algorithms_, std::move(entry), current_origin_, "algorithm");
}

const AlgorithmEntry& Registry::algorithm(const std::string& name) const {
  return find_entry(algorithms_, name, "algorithm", "algorithms");
}

std::vector<const AlgorithmEntry*> Registry::algorithms() const { return entries_of(algorithms_); }

std::string Registry::algorithm_names() const { return names_of(algorithms_); }

void Registry::add_policy(PolicyEntry entry) {
  add_entry(policies_, std::move(entry), current_origin_, "policy");
}

const PolicyEntry& Registry::policy(const std::string& name) const {
  return find_entry(policies_, name, "policy", "policies");
}

std::vector<const PolicyEntry*> Registry::policies() const { return entries_of(policies_); }

std::string Registry::policy_names() const { return names_of(policies_); }

}  // namespace uavmarl
