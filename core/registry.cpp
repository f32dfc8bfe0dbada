#include "core/registry.h"

#include "core/error.h"

namespace uavmarl {

void Registry::add_policy(PolicyEntry entry) {
  if (entry.name.empty()) throw UsageError(current_origin_ + ": registers a policy with no name");
  const auto existing = policies_.find(entry.name);
  if (existing != policies_.end()) {
    throw UsageError("policy '" + entry.name + "' from " + current_origin_ +
                     " is already registered by " + existing->second.origin);
  }
  entry.origin = current_origin_;
  const std::string name = entry.name;
  policies_.emplace(name, std::move(entry));
}

const PolicyEntry& Registry::policy(const std::string& name) const {
  const auto it = policies_.find(name);
  if (it == policies_.end()) {
    throw UsageError("unknown policy '" + name + "'; available policies are: " +
                     (policies_.empty() ? std::string("(none registered)") : policy_names()));
  }
  return it->second;
}

std::vector<const PolicyEntry*> Registry::policies() const {
  std::vector<const PolicyEntry*> entries;
  for (const auto& [name, entry] : policies_) entries.push_back(&entry);
  return entries;
}

std::string Registry::policy_names() const {
  std::string names;
  for (const auto& [name, entry] : policies_) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace uavmarl
