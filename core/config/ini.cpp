#include "core/config/ini.h"

#include <map>
#include <optional>

#include "core/config/text_file.h"
#include "core/error.h"

namespace uavmarl::config {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

bool is_comment(std::string_view trimmed) {
  return !trimmed.empty() && (trimmed.front() == '#' || trimmed.front() == ';');
}

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

bool is_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

// Where a line's context is reported from: "x.ini:12".
class LineError {
 public:
  LineError(std::string_view source, int line) : where_(std::string(source) + ":") {
    where_ += std::to_string(line);
  }
  [[noreturn]] void fail(const std::string& what) const { throw UsageError(where_ + ": " + what); }

 private:
  std::string where_;
};

// Text before an inline comment: '#' or ';' at the start or after whitespace.
std::string_view strip_inline_comment(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool marker = text[i] == '#' || text[i] == ';';
    if (marker && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      return trim(text.substr(0, i));
    }
  }
  return trim(text);
}

char unescape(char c, const LineError& error) {
  switch (c) {
    case '"':
    case '\\':
      return c;
    case 'n':
      return '\n';
    case 't':
      return '\t';
    case 'r':
      return '\r';
    default:
      error.fail(std::string("unknown escape '\\") + c + "' in a quoted value");
  }
}

// `text` starts with '"'. Returns the unescaped contents; only a comment may follow.
std::string parse_quoted(std::string_view text, const LineError& error) {
  std::string value;
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      value += unescape(text[++i], error);
    } else if (text[i] == '"') {
      const std::string_view rest = trim(text.substr(i + 1));
      if (!rest.empty() && !is_comment(rest)) error.fail("text after the closing quote");
      return value;
    } else {
      value += text[i];
    }
  }
  error.fail("a quoted value has no closing quote");
}

std::string parse_value(std::string_view text, const LineError& error) {
  const std::string_view value = trim(text);
  if (!value.empty() && value.front() == '"') return parse_quoted(value, error);
  return std::string(strip_inline_comment(value));
}

std::string parse_header(std::string_view line, const LineError& error) {
  const auto close = line.find(']');
  if (close == std::string_view::npos) error.fail("a section header has no closing ']'");
  const std::string_view rest = trim(line.substr(close + 1));
  if (!rest.empty() && !is_comment(rest)) error.fail("text after the section header");
  const std::string_view name = trim(line.substr(1, close - 1));
  if (!is_name(name)) error.fail("bad section name '[" + std::string(name) + "]'");
  return std::string(name);
}

IniEntry parse_assignment(std::string_view line, const std::string& section, int number,
                          const LineError& error) {
  const auto equals = line.find('=');
  if (equals == std::string_view::npos) {
    error.fail("expected 'key = value', '[section]' or a comment, got '" + std::string(line) + "'");
  }
  const std::string_view key = trim(line.substr(0, equals));
  if (!is_name(key)) error.fail("bad key '" + std::string(key) + "'");
  if (section.empty() && key.find('.') == std::string_view::npos) {
    error.fail("key '" + std::string(key) +
               "' is outside any [section]; put it under a [section] header or write its "
               "full name (section.key)");
  }
  std::string full_name = section.empty() ? std::string(key) : section + "." + std::string(key);
  return IniEntry{std::move(full_name), parse_value(line.substr(equals + 1), error), number};
}

}  // namespace

std::vector<IniEntry> parse_ini(std::string_view text, std::string_view source) {
  check_text(text, source);
  if (text.substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark) {
    text.remove_prefix(kUtf8ByteOrderMark.size());
  }
  std::vector<IniEntry> entries;
  std::map<std::string, int> first_line_of;
  std::string section;
  int number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view raw = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    const std::string_view line = trim(raw);
    if (line.empty() || is_comment(line)) continue;
    const LineError error(source, number);
    if (line.front() == '[') {
      section = parse_header(line, error);
      continue;
    }
    IniEntry entry = parse_assignment(line, section, number, error);
    const auto [it, inserted] = first_line_of.emplace(entry.key, number);
    if (!inserted) {
      error.fail(entry.key + " is set twice (first at line " + std::to_string(it->second) + ")");
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

namespace {

bool needs_quotes(std::string_view value) {
  if (value.empty()) return false;
  if (value.front() == ' ' || value.front() == '\t' || value.back() == ' ' ||
      value.back() == '\t' || value.front() == '"') {
    return true;
  }
  for (char c : value) {
    if (c == '#' || c == ';' || static_cast<unsigned char>(c) < 0x20) return true;
  }
  return false;
}

}  // namespace

std::string quote_ini_value(std::string_view value) {
  if (!needs_quotes(value)) return std::string(value);
  std::string quoted = "\"";
  for (char c : value) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      case '\r':
        quoted += "\\r";
        break;
      default:
        quoted += c;
    }
  }
  return quoted + "\"";
}

}  // namespace uavmarl::config
