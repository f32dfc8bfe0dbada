// `uavmarl scenario [--scenario FILE]`: checks the scenario and draws it.
// `uavmarl scenario --osm EXTRACT --out FILE.csv [--depot NAME ...]`: imports a city's
// hospitals and clinics from OpenStreetMap (core/osm/OSM.md), writes the scenario file and
// draws it.
#include <chrono>
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/env/env_keys.h"
#include "core/env/scenario_map.h"
#include "core/error.h"
#include "core/osm/city_file.h"
#include "core/osm/facility_reader.h"
#include "core/osm/import_report.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kScenarioOptions{
    .switches = {{"overwrite", "replace an existing --out file"}},
    .values = {
        {"osm", "FILE",
         std::string("OpenStreetMap extract to import: ") + osm::supported_osm_suffixes(), false},
        {"out", "FILE.csv", "where --osm writes the scenario file", false},
        {"depot", "NAME",
         "a facility of the extract that must be a depot (--osm); the other depots are "
         "the largest hospitals",
         true}}};

void draw(const Scenario& scenario, int fleet_size) {
  std::printf("%s: %dx%d cells of %g m, %zu depots, %zu clinics, %d UAVs\n\n",
              scenario.origin().c_str(), scenario.width(), scenario.height(), scenario.cell_m(),
              scenario.depots().size(), scenario.clinics().size(), fleet_size);
  std::fputs(format_scenario_map(scenario, fleet_size).c_str(), stdout);
  std::printf("\n");
  std::fputs(format_facility_table(scenario, fleet_size).c_str(), stdout);
}

void check_osm_options(const ParsedCommandLine& parsed, const EnvConfig& env) {
  const bool osm = parsed.value("osm").has_value();
  if (!osm && (parsed.value("out") || parsed.values.count("depot"))) {
    throw UsageError("scenario: --out and --depot go with --osm EXTRACT");
  }
  if (osm && !env.scenario_file.empty()) {
    throw UsageError(
        "scenario: give --osm EXTRACT (to import) or --scenario FILE (to draw), "
        "not both");
  }
  if (osm && !parsed.value("out")) {
    throw UsageError("scenario --osm: name the scenario file to write with --out FILE.csv");
  }
}

int import_city(const ParsedCommandLine& parsed, const EnvConfig& env) {
  osm::OsmImportRequest request;
  request.osm_path = *parsed.value("osm");
  if (const auto it = parsed.values.find("depot"); it != parsed.values.end()) {
    request.depot_names = it->second;
  }
  const std::string out = *parsed.value("out");
  const auto start = std::chrono::steady_clock::now();
  const osm::CityFile city = osm::write_city_file(
      request, env, out,
      parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace : h5::ExistingFile::kRefuse);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fputs(osm::import_warnings(city.import).c_str(), stderr);
  std::fputs(osm::import_summary(city.import, request, env, out, seconds).c_str(), stdout);
  std::printf("\n");
  draw(*city.scenario, env.fleet_size);
  return kExitOk;
}

}  // namespace

int run_scenario(const Args& args) {
  config::Schema schema;
  declare_env_keys(schema);
  const ParsedCommandLine parsed = parse_command_line(schema, "scenario", args, kScenarioOptions);
  if (parsed.help) {
    std::fputs(
        help_text(schema, "scenario", {"grid", "scenario", "fleet"}, kScenarioOptions).c_str(),
        stdout);
    return kExitOk;
  }
  const EnvConfig env = env_config_from(parsed.config);
  check_osm_options(parsed, env);
  if (parsed.value("osm")) return import_city(parsed, env);
  draw(*Scenario::load(env), env.fleet_size);
  return kExitOk;
}

}  // namespace uavmarl::cli
