// The whole of `uavmarl scenario --osm` but the printing, so that `uavmarl bench osm` times
// exactly what the command does: import the extract, make its scenario file, check the text
// as `--scenario` reads it (before anything is written), write it atomically.
#pragma once

#include <memory>
#include <string>

#include "core/env/scenario.h"
#include "core/io/atomic_file.h"
#include "core/osm/osm_import.h"

namespace uavmarl::osm {

struct CityFile {
  OsmImport import;
  std::shared_ptr<const Scenario> scenario;  // the file as --scenario loads it
};

// Throws what import_osm and write_text_atomically throw; nothing is left at out_path then.
CityFile write_city_file(const OsmImportRequest& request, const EnvConfig& config,
                         const std::string& out_path, h5::ExistingFile existing);

}  // namespace uavmarl::osm
