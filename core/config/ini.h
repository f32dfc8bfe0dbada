// Our own small INI syntax, because the product must say on which line a file is wrong
// (Boost's parse_config_file cannot). The grammar:
//   [section]                 a header; keys below it are section.key
//   key = value               whitespace around key and value is trimmed
//   # comment   ; comment     full-line, or inline after whitespace ("8  # UAVs")
//   full.name = value         allowed before any header, if the key contains a dot
//   key = "text # kept"       double quotes keep text literally; escapes \" \\ \n \t \r
// Blank lines are skipped, a UTF-8 byte-order mark and CR line ends are accepted.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace uavmarl::config {

struct IniEntry {
  std::string key;    // full name, "fleet.size"
  std::string value;  // unquoted text
  int line = 0;       // 1-based
};

// Parses INI text. Throws UsageError "SOURCE:LINE: ..." for a binary file, a malformed line,
// a key outside any section without a dot, or a key given twice in the file.
std::vector<IniEntry> parse_ini(std::string_view text, std::string_view source);

// `value` as the right-hand side of an INI line that parse_ini reads back as `value`:
// unchanged when that is safe, else in double quotes with escapes.
std::string quote_ini_value(std::string_view value);

}  // namespace uavmarl::config
