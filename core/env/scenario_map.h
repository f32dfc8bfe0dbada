// `uavmarl scenario`: the grid drawn as text, north up (depots A, B, ...; clinics a, b,
// ...), and the facility table with cells and the UAVs each depot is home to.
#pragma once

#include <string>

#include "core/env/scenario.h"

namespace uavmarl {

std::string format_scenario_map(const Scenario& scenario, int fleet_size);
std::string format_facility_table(const Scenario& scenario, int fleet_size);

}  // namespace uavmarl
