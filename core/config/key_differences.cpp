#include "core/config/key_differences.h"

#include "core/config/ini.h"
#include "core/config/ini_source.h"

namespace uavmarl::config {

std::vector<KeyDifference> key_differences(const Config& stored, const Config& wanted,
                                           const KeyFilter& left_out) {
  std::vector<KeyDifference> out;
  for (const KeySpec& spec : wanted.schema().keys()) {
    if (left_out && left_out(spec.name)) continue;
    if (stored.value(spec.name) != wanted.value(spec.name)) {
      out.push_back({spec.name, stored.get_text(spec.name), wanted.get_text(spec.name)});
    }
  }
  return out;
}

std::vector<KeyDifference> stored_key_differences(std::string_view stored_ini, const Config& wanted,
                                                  std::string_view source,
                                                  const KeyFilter& left_out) {
  std::vector<KeyDifference> out;
  // Only keys this schema knows may be applied; an unknown one is a difference itself.
  std::string known_text;
  for (const IniEntry& entry : parse_ini(stored_ini, source)) {
    if (left_out && left_out(entry.key)) continue;
    if (!wanted.schema().contains(entry.key)) {
      out.push_back({entry.key, entry.value, kNoSuchKey});
    } else {
      known_text += entry.key + " = " + quote_ini_value(entry.value) + "\n";
    }
  }
  Config stored(wanted.schema());
  apply_ini_text(stored, known_text, source);
  for (KeyDifference& d : key_differences(stored, wanted, left_out)) out.push_back(std::move(d));
  return out;
}

}  // namespace uavmarl::config
