// The configuration of the Python module: the CLI's schema (core/run/run_schema.h) layered
// the way the CLI layers it (cli/options.h): defaults < presets < INI files, in order <
// overrides. Keys, aliases, parsing and error messages are the CLI's; an override's origin
// in messages is "overrides" where the CLI says "command line".
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/config.h"
#include "core/registry.h"

namespace uavmarl::python {

inline constexpr std::string_view kOverridesOrigin = "overrides";

struct ConfigLayers {
  std::vector<std::string> presets;
  std::vector<std::string> ini_files;
  // (key or alias, value as text), applied in order.
  std::vector<std::pair<std::string, std::string>> overrides;
};

// Throws UsageError for an unknown preset, key or alias, a bad value, a missing or
// malformed INI file (with file and line), a rule across environment keys, or a scenario
// file that does not load: everything `uavmarl eval` refuses before running.
config::Config make_config(const Registry& registry, const ConfigLayers& layers);

// The configuration stored in a result file's `config` attribute (the run it came from),
// nn.precision at its default as `uavmarl eval` would act; or every key at its default when
// PATH holds none: loading the checkpoint then reports what is wrong with the file, in
// `uavmarl eval --checkpoint`'s words.
config::Config stored_config(const Registry& registry, const std::string& path);

}  // namespace uavmarl::python
