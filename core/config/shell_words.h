// The command line as one string a user can paste back into a POSIX shell, for the
// `command_line` attribute of result files (results/README.md): rerunning a result is a copy.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace uavmarl::config {

// `word` unchanged when it needs no quoting (letters, digits, and _ - . / : = , + @ %),
// else in single quotes ('it'\''s'); "" for an empty word.
std::string shell_quote(std::string_view word);

// The words quoted and joined with spaces: "uavmarl train --out 'my results/x.h5'".
std::string join_shell_words(const std::vector<std::string>& words);

}  // namespace uavmarl::config
