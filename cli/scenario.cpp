// `uavmarl scenario [--scenario FILE]`: checks the scenario and draws it.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/env/scenario_map.h"
#include "core/error.h"

namespace uavmarl::cli {

int run_scenario(const Args& args) {
  config::Schema schema;
  declare_env_keys(schema);
  const ParsedCommandLine parsed = parse_command_line(schema, "scenario", args);
  if (parsed.help) {
    std::fputs(help_text(schema, "scenario", {"grid", "scenario", "fleet"}).c_str(), stdout);
    return kExitOk;
  }
  const EnvConfig env = env_config_from(parsed.config);
  const auto scenario = Scenario::load(env);
  std::printf("%s: %dx%d cells of %g m, %zu depots, %zu clinics, %d UAVs\n\n",
              scenario->origin().c_str(), scenario->width(), scenario->height(), scenario->cell_m(),
              scenario->depots().size(), scenario->clinics().size(), env.fleet_size);
  std::fputs(format_scenario_map(*scenario, env.fleet_size).c_str(), stdout);
  std::printf("\n");
  std::fputs(format_facility_table(*scenario, env.fleet_size).c_str(), stdout);
  return kExitOk;
}

}  // namespace uavmarl::cli
