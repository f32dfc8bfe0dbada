// The rings of a multipolygon relation, from its member ways: OSM draws a large outline
// as several ways that meet end to end, so the ways are joined at shared end nodes
// (reversed where needed) until each chain closes. A chain that cannot close (the extract
// was cut through the outline, or a member is missing) is returned as it is; its closing
// edge is then implied, so its footprint is an approximation and never an error.
#pragma once

#include <cstdint>
#include <vector>

namespace uavmarl::osm {

using NodeIds = std::vector<int64_t>;

// Joins `ways` (node ids in order) into rings, in a deterministic order: each ring starts
// with the first unused way, in the order given. Empty ways are skipped.
std::vector<NodeIds> assemble_rings(const std::vector<NodeIds>& ways);

}  // namespace uavmarl::osm
