#include "core/config/text_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace uavmarl::config {
namespace {

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// Length of the valid UTF-8 sequence at `at`, or 0 if it is not one (overlong forms,
// surrogates and code points above U+10FFFF are refused, as RFC 3629 says).
std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto c = static_cast<unsigned char>(text[at]);
  if (c < 0x80) return 1;
  std::size_t length = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    length = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    length = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    length = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  const auto second = static_cast<unsigned char>(text[at + 1]);
  if (second < lo || second > hi) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (!is_continuation(static_cast<unsigned char>(text[at + i]))) return 0;
  }
  return length;
}

int line_of(std::string_view text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

[[noreturn]] void throw_not_text(std::string_view text, std::string_view source, std::size_t at,
                                 const char* why) {
  throw UsageError(std::string(source) + ":" + std::to_string(line_of(text, at)) +
                   ": not a text file (" + why + ")");
}

}  // namespace

std::string_view trim(std::string_view text, std::string_view whitespace) {
  const auto first = text.find_first_not_of(whitespace);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(whitespace);
  return text.substr(first, last - first + 1);
}

void check_text(std::string_view text, std::string_view source) {
  std::size_t at = 0;
  while (at < text.size()) {
    if (text[at] == '\0') throw_not_text(text, source, at, "NUL byte");
    const std::size_t length = utf8_sequence_length(text, at);
    if (length == 0) throw_not_text(text, source, at, "invalid UTF-8");
    at += length;
  }
}

std::string read_text_file(const std::string& path, std::string_view kind) {
  namespace fs = std::filesystem;
  const std::string what(kind);
  std::error_code error;
  const auto status = fs::status(path, error);
  if (!fs::exists(status)) throw UsageError(what + " '" + path + "' not found");
  if (fs::is_directory(status)) {
    throw UsageError(what + " '" + path + "' is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw UsageError("cannot read " + what + " '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) {
    throw UsageError("cannot read " + what + " '" + path + "': " + std::strerror(errno));
  }
  std::string text = std::move(bytes).str();
  check_text(text, path);
  return text;
}

}  // namespace uavmarl::config
