// "Did you mean ...?" for unknown keys and options: a typo should cost the user one glance at
// the message, not a trip to the documentation.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace uavmarl::config {

// Levenshtein distance (insertions, deletions, substitutions each cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidates close to `word`, nearest first (ties in candidate order), at most
// `max_results`. Close means an edit distance of at most max(2, |word| / 3), or `word` being
// the part after the dot of a candidate ("size" -> "fleet.size").
std::vector<std::string> close_matches(std::string_view word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_results = 3);

// "a, b or c"; empty for no words.
std::string join_alternatives(const std::vector<std::string>& words);
// "a, b, c" (with `separator` between words).
std::string join_words(const std::vector<std::string>& words, std::string_view separator = ", ");

}  // namespace uavmarl::config
