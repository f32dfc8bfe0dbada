#include "core/nn/hidden_sizes.h"

#include <sstream>

#include "core/error.h"

namespace uavmarl {

std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& key) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      const int size = std::stoi(item, &used);
      if (used != item.size() || size < 1) throw std::invalid_argument("size");
      sizes.push_back(size);
    } catch (const std::exception&) {
      throw UsageError(key + ": '" + text +
                       "' is not a list of layer sizes; allowed: "
                       "positive integers separated by commas, e.g. 512,256,128");
    }
  }
  if (sizes.empty()) throw UsageError(key + ": needs at least one hidden layer size");
  return sizes;
}

std::string format_hidden_sizes(const std::vector<int>& sizes) {
  std::string text;
  for (const int size : sizes) text += (text.empty() ? "" : ",") + std::to_string(size);
  return text;
}

}  // namespace uavmarl
