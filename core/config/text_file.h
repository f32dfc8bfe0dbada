// Reading a configuration file (or another text input, such as a scenario) whole, with errors a
// user can act on: a missing file, a directory, a permission problem, or a binary file (NUL bytes,
// invalid UTF-8) passed where an INI file was meant, each named with the path (and line, where
// there is one).
#pragma once

#include <string>
#include <string_view>

namespace uavmarl::config {

// The file's bytes. Throws UsageError: "config file 'x.ini' not found", "... is a
// directory", "cannot read config file 'x.ini': Permission denied", or the check_text error;
// KIND names what the file is ("scenario file").
std::string read_text_file(const std::string& path, std::string_view kind = "config file");

// TEXT without the WHITESPACE characters at its ends: what the INI and scenario readers
// take of a line or a field.
std::string_view trim(std::string_view text, std::string_view whitespace = " \t");

// Throws UsageError "SOURCE:LINE: not a text file (NUL byte)" or "(invalid UTF-8)".
void check_text(std::string_view text, std::string_view source);

}  // namespace uavmarl::config
