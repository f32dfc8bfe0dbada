// `uavmarl list`: what is registered, one line each, and which plug-ins were loaded.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/error.h"

namespace uavmarl::cli {

int run_list(const Args& args) {
  Registry& registry = registry_for(args);
  const config::Schema schema;
  const ParsedCommandLine parsed = parse_command_line(schema, "list", args);
  if (parsed.help) {
    std::fputs(help_text(schema, "list").c_str(), stdout);
    return kExitOk;
  }
  std::printf("algorithms:\n");
  for (const AlgorithmEntry* entry : registry.algorithms()) {
    std::printf("  %-12s %s  [%s]\n", entry->name.c_str(), entry->description.c_str(),
                entry->origin.c_str());
  }
  std::printf("policies:\n");
  for (const PolicyEntry* entry : registry.policies()) {
    std::printf("  %-12s %s  [%s]\n", entry->name.c_str(), entry->description.c_str(),
                entry->origin.c_str());
  }
  std::printf("plug-ins loaded:\n");
  if (registry.plugins().empty()) std::printf("  (none)\n");
  for (const std::string& path : registry.plugins()) std::printf("  %s\n", path.c_str());
  return kExitOk;
}

}  // namespace uavmarl::cli
