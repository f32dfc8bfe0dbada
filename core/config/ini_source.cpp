#include "core/config/ini_source.h"

#include "core/config/ini.h"
#include "core/config/text_file.h"

namespace uavmarl::config {

void apply_ini_text(Config& config, std::string_view text, std::string_view source) {
  for (const IniEntry& entry : parse_ini(text, source)) {
    config.set(entry.key, entry.value, std::string(source) + ":" + std::to_string(entry.line));
  }
}

void apply_ini_file(Config& config, const std::string& path) {
  apply_ini_text(config, read_text_file(path), path);
}

}  // namespace uavmarl::config
