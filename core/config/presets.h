// Named configurations compiled into the binary (`--preset NAME`), so a published parameter
// set is one word to use and never depends on the source tree being present at run time.
// `paper-table`: the values of the paper's parameter table where they differ from the
// defaults, which follow its experimental section (core/env/RULES.md).
#pragma once

#include <string_view>
#include <vector>

#include "core/config/config.h"

namespace uavmarl::config {

struct Preset {
  std::string_view name;
  std::string_view description;
  std::string_view ini_text;
};

const std::vector<Preset>& known_presets();

// The preset called `name`. Throws UsageError "unknown preset 'x'; known presets: ...".
const Preset& find_preset(std::string_view name);

// Applies the preset's INI text; origins read "preset NAME:LINE".
void apply_preset(Config& config, std::string_view name);

}  // namespace uavmarl::config
