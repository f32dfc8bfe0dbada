// Text files compiled into the library (embed_text_file in the top CMakeLists.txt).
#pragma once

namespace uavmarl::embedded {
extern const char* const kBrusselsFacilitiesCsv;   // experiments/scenarios/brussels_facilities.csv
extern const char* const kPaperTablePresetIni;     // experiments/presets/paper-table.ini
extern const char* const kRllibDefaultsPresetIni;  // experiments/presets/rllib-defaults.ini
// The operations page of `uavmarl serve` (core/serve/page/).
extern const char* const kServePageHtml;  // core/serve/page/index.html
extern const char* const kServePageJs;    // core/serve/page/app.js
extern const char* const kServePageCss;   // core/serve/page/style.css
}  // namespace uavmarl::embedded
