// /scenario (results/README.md): the facilities a run used, as compound tables `depots` and
// `clinics` (name, lat, lon, x, y), with the grid's size as attributes.
#pragma once

#include "core/env/scenario.h"
#include "core/io/file.h"

namespace uavmarl {

void write_scenario(h5::File& file, const Scenario& scenario);

}  // namespace uavmarl
