// Layering INI text onto a Config: each `key = value` line is a Config::set whose origin is
// "SOURCE:LINE", so an unknown key or a bad value points at the line to fix.
#pragma once

#include <string>
#include <string_view>

#include "core/config/config.h"

namespace uavmarl::config {

// Parses `text` (named `source` in messages) and sets every key it gives, in file order.
void apply_ini_text(Config& config, std::string_view text, std::string_view source);

// Reads `path` (see read_text_file for the errors) and applies it; the origin is the path.
void apply_ini_file(Config& config, const std::string& path);

}  // namespace uavmarl::config
