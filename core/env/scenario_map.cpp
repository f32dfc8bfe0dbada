#include "core/env/scenario_map.h"

#include <cstdio>

namespace uavmarl {
namespace {

char depot_symbol(int d) { return d < 26 ? static_cast<char>('A' + d) : '#'; }
char clinic_symbol(int c) { return c < 26 ? static_cast<char>('a' + c) : '+'; }

std::string homes_of(int depot, int depots, int fleet_size) {
  std::string homes;
  for (int i = depot; i < fleet_size; i += depots)
    homes += (homes.empty() ? "" : " ") + std::to_string(i);
  return homes.empty() ? "-" : homes;
}

}  // namespace

std::string format_scenario_map(const Scenario& scenario, int fleet_size) {
  (void)fleet_size;
  std::string map;
  char label[16];
  for (int y = scenario.height() - 1; y >= 0; --y) {
    std::snprintf(label, sizeof label, "%3d ", y);
    map += label;
    for (int x = 0; x < scenario.width(); ++x) {
      const Cell c{x, y};
      const int depot = scenario.depot_at(c);
      const int clinic = scenario.clinic_at(c);
      map += depot >= 0 ? depot_symbol(depot) : clinic >= 0 ? clinic_symbol(clinic) : '.';
      map += ' ';
    }
    map += '\n';
  }
  std::string axis = "    ";
  for (int x = 0; x < scenario.width(); x += 5) {
    std::snprintf(label, sizeof label, "%-10d", x);  // 5 cells of 2 characters
    axis += label;
  }
  map += axis.substr(0, 4 + 2 * scenario.width());
  map +=
      "  (x east, y north; cell " + std::to_string(static_cast<int>(scenario.cell_m())) + " m)\n";
  return map;
}

std::string format_facility_table(const Scenario& scenario, int fleet_size) {
  std::string table = "  sym role    x   y        lat        lon  name (UAV homes | supplied by)\n";
  char row[256];
  const int depots = static_cast<int>(scenario.depots().size());
  for (int d = 0; d < depots; ++d) {
    const Facility& f = scenario.depots()[d];
    std::snprintf(row, sizeof row, "  %c   depot  %3d %3d %10.5f %10.5f  %s (homes of UAVs %s)\n",
                  depot_symbol(d), f.cell.x, f.cell.y, f.lat, f.lon, f.name.c_str(),
                  homes_of(d, depots, fleet_size).c_str());
    table += row;
  }
  for (int c = 0; c < static_cast<int>(scenario.clinics().size()); ++c) {
    const Facility& f = scenario.clinics()[c];
    std::snprintf(row, sizeof row, "  %c   clinic %3d %3d %10.5f %10.5f  %s (from %c)\n",
                  clinic_symbol(c), f.cell.x, f.cell.y, f.lat, f.lon, f.name.c_str(),
                  depot_symbol(scenario.source_depot(c)));
    table += row;
  }
  return table;
}

}  // namespace uavmarl
