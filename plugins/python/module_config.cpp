#include "plugins/python/module_config.h"

#include <filesystem>

#include "core/config/ini_source.h"
#include "core/config/presets.h"
#include "core/config/value_text.h"
#include "core/env/env_keys.h"
#include "core/env/scenario.h"
#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/run/run_schema.h"

namespace uavmarl::python {

config::Config make_config(const Registry& registry, const ConfigLayers& layers) {
  config::Config config(run_schema(registry));
  for (const auto& preset : layers.presets) config::apply_preset(config, preset);
  for (const auto& file : layers.ini_files) config::apply_ini_file(config, file);
  for (const auto& [key, text] : layers.overrides) {
    // Short aliases too, as on the command line (`fleet` for fleet.size).
    const config::KeySpec* alias = config.schema().find_alias(key);
    config.set(alias ? alias->name : key, text, kOverridesOrigin);
  }
  // The checks `uavmarl eval` makes before its first episode.
  Scenario::load(env_config_from(config));
  return config;
}

config::Config stored_config(const Registry& registry, const std::string& path) {
  config::Config config(run_schema(registry));
  if (!std::filesystem::is_regular_file(path)) return config;
  std::string text;
  try {
    const h5::File file = h5::File::open_read_only(path);
    if (!h5::has_attr(file, "config")) return config;
    text = h5::read_string_attr(file, "config");
  } catch (const RunError&) {
    return config;
  }
  config::apply_ini_text(config, text, path + ":config");
  // As `uavmarl eval --checkpoint` with no --nn.precision: the weights are fp32 masters,
  // and a run trained in bf16 acts in the evaluating default (core/train/checkpoint_policy.h).
  if (const config::KeySpec* precision = config.schema().find("nn.precision")) {
    config.set(precision->name, config::format_value(precision->default_value, precision->type),
               config::kDefaultOrigin);
  }
  return config;
}

}  // namespace uavmarl::python
