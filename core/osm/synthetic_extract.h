// A synthetic OpenStreetMap extract for `uavmarl bench osm`: a city-like file of a given
// number of nodes, most of them untagged street nodes, with facilities of every kind the
// importer reads (hospital and clinic nodes, hospital ways, multipolygon relations with an
// inner ring) and some it must ignore (schools, pharmacies), spread over a region three
// times the grid's size in each direction, so that most of it lies outside the grid's box.
// Deterministic for a seed; written with libosmium as XML or PBF by the file's suffix.
#pragma once

#include <cstdint>
#include <string>

#include "core/env/env_config.h"

namespace uavmarl::osm {

struct SyntheticExtractSpec {
  int64_t nodes = 1'000'000;  // every node of the file, geometry included
  uint64_t seed = 1;
};

struct SyntheticExtractCounts {
  int64_t nodes = 0;
  int64_t ways = 0;
  int64_t relations = 0;
  int64_t facilities = 0;  // medical facilities written (nodes, ways, relations)
};

// Writes the extract to `path` (.osm or .osm.pbf), replacing a file there. Throws RunError
// when it cannot be written.
SyntheticExtractCounts write_synthetic_extract(const std::string& path,
                                               const SyntheticExtractSpec& spec,
                                               const EnvConfig& config);

}  // namespace uavmarl::osm
