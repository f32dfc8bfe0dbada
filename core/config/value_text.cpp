#include "core/config/value_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <system_error>

#include "core/error.h"

namespace uavmarl::config {
namespace {

constexpr int kMaxInt64Digits = 19;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view take_digits(std::string_view& rest) {
  std::size_t n = 0;
  while (n < rest.size() && is_digit(rest[n])) ++n;
  const std::string_view digits = rest.substr(0, n);
  rest.remove_prefix(n);
  return digits;
}

// Consumes an optional sign; returns true for '-'.
bool take_sign(std::string_view& rest) {
  if (rest.empty() || (rest.front() != '-' && rest.front() != '+')) return false;
  const bool negative = rest.front() == '-';
  rest.remove_prefix(1);
  return negative;
}

// Power of ten of a count suffix, or -1 when `c` is not one.
int suffix_exponent(char c) {
  switch (c) {
    case 'k':
    case 'K':
      return 3;
    case 'M':
      return 6;
    case 'G':
      return 9;
    default:
      return -1;
  }
}

// The decimal exponent after 'e'/'E', if any; nullopt when malformed.
std::optional<int> take_exponent(std::string_view& rest) {
  if (rest.empty() || (rest.front() != 'e' && rest.front() != 'E')) return 0;
  rest.remove_prefix(1);
  const bool negative = take_sign(rest);
  const std::string_view digits = take_digits(rest);
  if (digits.empty()) return std::nullopt;
  // Anything past 4 digits is far outside int64 either way; cap it to stay in int.
  int exponent = 0;
  for (char c : digits.substr(0, std::min<std::size_t>(digits.size(), 4))) {
    exponent = exponent * 10 + (c - '0');
  }
  if (digits.size() > 4) exponent = 10000;
  return negative ? -exponent : exponent;
}

// Scales the decimal digits `digits` by 10^exponent exactly into an int64.
Parsed<std::int64_t> scale_exactly(std::string_view digits, int exponent) {
  const auto first = digits.find_first_not_of('0');
  if (first == std::string_view::npos) return {0, ""};
  digits.remove_prefix(first);
  if (exponent < 0) {
    const auto drop = static_cast<std::size_t>(-exponent);
    if (drop >= digits.size() ||
        digits.substr(digits.size() - drop).find_first_not_of('0') != std::string_view::npos) {
      return {0, "is not a whole number"};
    }
    digits.remove_suffix(drop);
    exponent = 0;
  }
  if (digits.size() + static_cast<std::size_t>(exponent) > kMaxInt64Digits) {
    return {0, "is too large"};
  }
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc{}) return {0, "is too large"};
  for (int i = 0; i < exponent; ++i) {
    if (value > std::numeric_limits<std::int64_t>::max() / 10) return {0, "is too large"};
    value *= 10;
  }
  return {value, ""};
}

std::string lowercase(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

}  // namespace

Parsed<std::int64_t> parse_integer(std::string_view text) {
  std::string_view rest = text;
  const bool negative = take_sign(rest);
  const std::string_view digits = take_digits(rest);
  if (digits.empty() || !rest.empty()) return {0, "is not an integer"};
  std::string signed_digits = negative ? "-" : "";
  signed_digits += digits;
  std::int64_t value = 0;
  const char* first = signed_digits.data();
  const auto [end, error] = std::from_chars(first, first + signed_digits.size(), value);
  if (error != std::errc{}) return {0, "is too large"};
  return {value, ""};
}

Parsed<std::int64_t> parse_count(std::string_view text) {
  std::string_view rest = text;
  const bool negative = take_sign(rest);
  const std::string_view whole = take_digits(rest);
  std::string_view fraction;
  if (!rest.empty() && rest.front() == '.') {
    rest.remove_prefix(1);
    fraction = take_digits(rest);
  }
  const auto exponent = take_exponent(rest);
  int suffix = 0;
  if (exponent && rest.size() == 1 && suffix_exponent(rest.front()) >= 0) {
    suffix = suffix_exponent(rest.front());
    rest.remove_prefix(1);
  }
  if ((whole.empty() && fraction.empty()) || !exponent || !rest.empty()) {
    return {0, "is not a count"};
  }
  std::string digits;
  digits.reserve(whole.size() + fraction.size());
  digits.append(whole).append(fraction);
  auto scaled = scale_exactly(digits, *exponent + suffix - static_cast<int>(fraction.size()));
  if (negative) scaled.value = -scaled.value;
  return scaled;
}

Parsed<double> parse_real(std::string_view text) {
  std::string_view rest = text;
  const bool explicit_plus = !rest.empty() && rest.front() == '+';
  if (explicit_plus) rest.remove_prefix(1);
  // from_chars takes no '+' itself, but would accept the '-' of "+-5".
  if (rest.empty() || (explicit_plus && rest.front() == '-')) {
    return {0.0, "is not a real number"};
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), value);
  if (error == std::errc::result_out_of_range) return {0.0, "is too large"};
  if (error != std::errc{} || end != rest.data() + rest.size() || !std::isfinite(value)) {
    return {0.0, "is not a real number"};
  }
  return {value, ""};
}

Parsed<bool> parse_bool(std::string_view text) {
  const std::string lower = lowercase(text);
  if (lower == "true" || lower == "yes" || lower == "on" || lower == "1") return {true, ""};
  if (lower == "false" || lower == "no" || lower == "off" || lower == "0") return {false, ""};
  return {false, "is not a bool"};
}

std::string format_real(double value) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), end);
}

std::string format_value(const Value& value, KeyType type) {
  switch (type) {
    case KeyType::kInteger:
    case KeyType::kCount:
      return std::to_string(std::get<std::int64_t>(value));
    case KeyType::kReal:
      return format_real(std::get<double>(value));
    case KeyType::kBool:
      return std::get<bool>(value) ? "true" : "false";
    case KeyType::kString:
    case KeyType::kChoice:
      return std::get<std::string>(value);
  }
  return "";
}

namespace {

bool holds_type(const Value& value, KeyType type) {
  switch (type) {
    case KeyType::kInteger:
    case KeyType::kCount:
      return std::holds_alternative<std::int64_t>(value);
    case KeyType::kReal:
      return std::holds_alternative<double>(value);
    case KeyType::kBool:
      return std::holds_alternative<bool>(value);
    case KeyType::kString:
    case KeyType::kChoice:
      return std::holds_alternative<std::string>(value);
  }
  return false;
}

std::string number_problem(const KeySpec& spec, double number) {
  if (spec.min_value) {
    const bool below = spec.min_exclusive ? number <= *spec.min_value : number < *spec.min_value;
    if (below) return "is out of range";
  }
  if (spec.max_value && number > *spec.max_value) return "is out of range";
  return "";
}

}  // namespace

std::string value_problem(const KeySpec& spec, const Value& value) {
  if (!holds_type(value, spec.type)) return "has the wrong type";
  switch (spec.type) {
    case KeyType::kInteger: {
      const auto number = std::get<std::int64_t>(value);
      if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max()) {
        return "is too large";
      }
      return number_problem(spec, static_cast<double>(number));
    }
    case KeyType::kCount:
      return number_problem(spec, static_cast<double>(std::get<std::int64_t>(value)));
    case KeyType::kReal: {
      const double number = std::get<double>(value);
      if (!std::isfinite(number)) return "is not a finite number";
      return number_problem(spec, number);
    }
    case KeyType::kChoice: {
      const auto& word = std::get<std::string>(value);
      const bool known =
          std::find(spec.choices.begin(), spec.choices.end(), word) != spec.choices.end();
      return known ? "" : "is not one of the choices";
    }
    case KeyType::kBool:
    case KeyType::kString:
      return "";
  }
  return "";
}

namespace {

[[noreturn]] void throw_bad_value(const KeySpec& spec, std::string_view text,
                                  std::string_view problem, std::string_view origin) {
  throw UsageError(spec.name + ": '" + std::string(text) + "' " + std::string(problem) +
                   " (origin: " + std::string(origin) + "); allowed: " + describe_allowed(spec));
}

template <typename T>
Value checked(const KeySpec& spec, std::string_view text, std::string_view origin,
              const Parsed<T>& parsed) {
  if (!parsed.ok()) throw_bad_value(spec, text, parsed.problem, origin);
  return Value(parsed.value);
}

}  // namespace

Value parse_value(const KeySpec& spec, std::string_view text, std::string_view origin) {
  Value value;
  switch (spec.type) {
    case KeyType::kInteger:
      value = checked(spec, text, origin, parse_integer(text));
      break;
    case KeyType::kCount:
      value = checked(spec, text, origin, parse_count(text));
      break;
    case KeyType::kReal:
      value = checked(spec, text, origin, parse_real(text));
      break;
    case KeyType::kBool:
      value = checked(spec, text, origin, parse_bool(text));
      break;
    case KeyType::kString:
    case KeyType::kChoice:
      value = std::string(text);
      break;
  }
  const std::string problem = value_problem(spec, value);
  if (!problem.empty()) throw_bad_value(spec, text, problem, origin);
  return value;
}

}  // namespace uavmarl::config
