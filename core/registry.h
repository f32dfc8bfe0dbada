// Named registry of algorithms and policies.
// Built-ins register explicitly from one function; shared-library plug-ins register
// through their entry point (plugins/plugin_api.h). A duplicate name is rejected, and an
// unknown name is answered with the valid ones.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/algorithm.h"
#include "core/policy.h"

namespace uavmarl {

struct PolicyEntry {
  std::string name;
  std::string description;  // one line, for `uavmarl list`
  PolicyFactory make = nullptr;
  std::string origin = {};  // set by the registry: "built-in" or the plug-in's path
};

class Registry {
 public:
  // Throws UsageError on an empty or duplicate name.
  void add_policy(PolicyEntry entry);
  // Throws UsageError naming the available policies.
  const PolicyEntry& policy(const std::string& name) const;
  bool has_policy(const std::string& name) const { return policies_.count(name) != 0; }
  std::vector<const PolicyEntry*> policies() const;  // sorted by name
  std::string policy_names() const;                  // "greedy, random"

  // Throws UsageError on an empty or duplicate name.
  void add_algorithm(AlgorithmEntry entry);
  // Throws UsageError naming the available algorithms.
  const AlgorithmEntry& algorithm(const std::string& name) const;
  bool has_algorithm(const std::string& name) const { return algorithms_.count(name) != 0; }
  std::vector<const AlgorithmEntry*> algorithms() const;  // sorted by name
  std::string algorithm_names() const;

  // Entries added while a plug-in registers are stamped with its path.
  void set_current_origin(std::string origin) { current_origin_ = std::move(origin); }
  void note_plugin(std::string path) { plugins_.push_back(std::move(path)); }
  const std::vector<std::string>& plugins() const { return plugins_; }

 private:
  std::map<std::string, PolicyEntry> policies_;
  std::map<std::string, AlgorithmEntry> algorithms_;
  std::vector<std::string> plugins_;
  std::string current_origin_ = "built-in";
};

}  // namespace uavmarl
