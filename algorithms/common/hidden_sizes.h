// The `<algo>.hidden` keys: a comma-separated list of hidden layer sizes (RLlib's
// `fcnet_hiddens`), e.g. "512,256,128".
#pragma once

#include <string>
#include <vector>

namespace uavmarl {

// "512,256,128" -> {512, 256, 128}; throws UsageError naming KEY on anything else.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& key);
// "512,256,128": the text parse_hidden_sizes reads.
std::string format_hidden_sizes(const std::vector<int>& sizes);

}  // namespace uavmarl
