// What `uavmarl scenario --osm` tells the user after an import: what was read, what was
// kept, what was left out (warnings, the first few of them), and how to use the file.
#pragma once

#include <string>

#include "core/env/env_config.h"
#include "core/osm/osm_import.h"

namespace uavmarl::osm {

// More warnings than this are counted, not listed: a large extract can have hundreds.
inline constexpr size_t kWarningsShown = 20;

std::string import_summary(const OsmImport& import, const OsmImportRequest& request,
                           const EnvConfig& config, const std::string& out_path, double seconds);

// One "warning: ..." line per warning up to kWarningsShown, then how many more.
std::string import_warnings(const OsmImport& import);

}  // namespace uavmarl::osm
