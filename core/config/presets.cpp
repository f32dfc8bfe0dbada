#include "core/config/presets.h"

#include <string>

#include "core/config/close_matches.h"
#include "core/config/ini_source.h"
#include "core/embedded.h"
#include "core/error.h"

namespace uavmarl::config {

const std::vector<Preset>& known_presets() {
  static const std::vector<Preset> presets = {
      {"paper-table", "the paper's parameter table: 4 clinics, deadlines 10/20/50 steps",
       embedded::kPaperTablePresetIni},
      {"rllib-defaults",
       "RLlib's literal PPO defaults and the paper's reward table as written (table shaping)",
       embedded::kRllibDefaultsPresetIni},
  };
  return presets;
}

const Preset& find_preset(std::string_view name) {
  std::vector<std::string> names;
  for (const Preset& preset : known_presets()) {
    if (preset.name == name) return preset;
    names.emplace_back(preset.name);
  }
  std::string message = "unknown preset '" + std::string(name) + "'";
  const auto matches = close_matches(name, names);
  if (!matches.empty()) message += "; did you mean " + join_alternatives(matches) + "?";
  throw UsageError(message + "; known presets: " + join_words(names));
}

void apply_preset(Config& config, std::string_view name) {
  const Preset& preset = find_preset(name);
  apply_ini_text(config, preset.ini_text, "preset " + std::string(preset.name));
}

}  // namespace uavmarl::config
