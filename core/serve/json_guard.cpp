#include "core/serve/json_guard.h"

#include <algorithm>

namespace uavmarl {
namespace {

// Counts, outside strings, the values and the nesting of BODY, stopping at the first limit
// passed. A malformed body passes here and is refused by the parser.
struct ShapeScan {
  int depth = 0;
  std::size_t values = 1;  // the top-level value; each ',' starts another
  bool in_string = false;
  bool escaped = false;

  std::optional<std::string> feed(char c) {
    if (c == '\0') return "the body holds a NUL byte; send JSON text only";
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      return std::nullopt;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return "the body nests arrays and objects deeper than " + std::to_string(kMaxJsonDepth) +
               " levels";
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && ++values > kMaxJsonValues) {
      return "the body holds more than " + std::to_string(kMaxJsonValues) + " JSON values";
    }
    return std::nullopt;
  }
};

// "1 value", "3 values".
std::string counted(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// The first kMaxEchoedChars bytes of TEXT, shortened to end between two UTF-8 characters:
// the message goes out as JSON, which must not hold half a character.
std::string_view echoed_prefix(std::string_view text) {
  std::size_t cut = std::min(text.size(), kMaxEchoedChars);
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  return text.substr(0, cut);
}

}  // namespace

std::optional<std::string> json_shape_problem(std::string_view body) {
  ShapeScan scan;
  for (const char c : body) {
    if (auto problem = scan.feed(c)) return problem;
  }
  return std::nullopt;
}

std::string describe_json_value(const nlohmann::json& value) {
  if (value.is_array()) return "an array of " + counted(value.size(), "value");
  if (value.is_object()) return "an object of " + counted(value.size(), "field");
  if (value.is_string()) {
    const auto& text = value.get_ref<const std::string&>();
    if (text.size() <= kMaxEchoedChars) return "the string " + value.dump();
    return "the string " + nlohmann::json(std::string(echoed_prefix(text))).dump() + "... (" +
           counted(text.size(), "byte") + ")";
  }
  return value.dump();  // a number, boolean or null: a few characters
}

std::string quoted_text(std::string_view text) {
  if (text.size() <= kMaxEchoedChars) return "'" + std::string(text) + "'";
  return "'" + std::string(echoed_prefix(text)) + "...' (" + counted(text.size(), "byte") + ")";
}

}  // namespace uavmarl
