#include "core/sweep/config_difference.h"

#include "core/config/ini.h"
#include "core/config/ini_source.h"
#include "core/error.h"

namespace uavmarl::sweep {

bool is_how_it_runs(std::string_view key) {
  return key == "run.threads" || key == "run.quiet" || key == "run.log_every" || key == "run.out";
}

std::optional<KeyDifference> first_difference(const config::Config& stored,
                                              const config::Config& wanted) {
  for (const config::KeySpec& spec : wanted.schema().keys()) {
    if (is_how_it_runs(spec.name)) continue;
    if (stored.value(spec.name) != wanted.value(spec.name)) {
      return KeyDifference{spec.name, stored.get_text(spec.name), wanted.get_text(spec.name)};
    }
  }
  return std::nullopt;
}

std::optional<KeyDifference> stored_difference(std::string_view stored_ini,
                                               const config::Config& wanted,
                                               std::string_view source) {
  config::Config stored(wanted.schema());
  // Only keys this schema knows may be compared; an unknown one is a difference itself.
  for (const config::IniEntry& entry : config::parse_ini(stored_ini, source)) {
    if (!wanted.schema().contains(entry.key)) {
      return KeyDifference{entry.key, entry.value, "(no such key)"};
    }
  }
  config::apply_ini_text(stored, stored_ini, source);
  return first_difference(stored, wanted);
}

std::string mismatch_message(const std::string& file, const KeyDifference& difference) {
  const auto shown = [](const std::string& text) { return "'" + text + "'"; };
  return "'" + file +
         "' was written by a different sweep configuration (a results folder holding files "
         "from a different sweep configuration): " +
         difference.key + " is " + shown(difference.stored) + " there and " +
         shown(difference.wanted) +
         " here. Rerun with the same configuration, choose another --run.experiment, or pass "
         "--overwrite to redo the sweep's cells";
}

}  // namespace uavmarl::sweep
