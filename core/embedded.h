// Text files compiled into the library (see cmake/Embed.cmake).
#pragma once

namespace uavmarl::embedded {
extern const char* const kBrusselsFacilitiesCsv;   // experiments/scenarios/brussels_facilities.csv
extern const char* const kPaperTablePresetIni;     // experiments/presets/paper-table.ini
extern const char* const kRllibDefaultsPresetIni;  // experiments/presets/rllib-defaults.ini
}  // namespace uavmarl::embedded
