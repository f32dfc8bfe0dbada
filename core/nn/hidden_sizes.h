// The `<algo>.hidden` keys and bench.nn_hidden: a comma-separated list of hidden layer
// sizes (RLlib's `fcnet_hiddens`), e.g. "512,256,128".
#pragma once

#include <string>
#include <vector>

#include "core/config/key_spec.h"

namespace uavmarl {

// "512,256,128" -> {512, 256, 128}; throws UsageError naming KEY on anything else.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& key);
// "512,256,128": the text parse_hidden_sizes reads.
std::string format_hidden_sizes(const std::vector<int>& sizes);

// The field codec of a `hidden` key (core/config/field_binding.h).
struct HiddenSizesCodec {
  config::Value to_value(const std::vector<int>& sizes) const { return format_hidden_sizes(sizes); }
  std::vector<int> from_value(const config::Value& value, const std::string& key) const {
    return parse_hidden_sizes(std::get<std::string>(value), key);
  }
};

}  // namespace uavmarl
