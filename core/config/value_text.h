// Text <-> typed value, for every key type. INI files and the command line both hand us text;
// parsing it in one place means `2M` and `yes` mean the same everywhere, and formatting it in
// one place means `to_ini()` writes exactly what these parsers read back.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/config/key_spec.h"

namespace uavmarl::config {

// A parse outcome: a value, or the reason there is none ("is not an integer").
template <typename T>
struct Parsed {
  T value{};
  std::string problem;  // empty on success
  bool ok() const { return problem.empty(); }
};

// Plain whole number with optional sign: "8", "-3", "+3". No fractions, no exponent.
Parsed<std::int64_t> parse_integer(std::string_view text);
// Whole number, possibly written with an exponent or a suffix (k = 1e3, M = 1e6, G = 1e9):
// "2000000", "2e6", "2M", "500k", "1.5M", "2.5e3". Exact (no floating point), so 1.5M is
// 1500000; a result that is not whole ("1.2345k") is refused.
Parsed<std::int64_t> parse_count(std::string_view text);
// Finite decimal number: "0.2", "1e-3", "-15", ".5". Refuses inf and nan.
Parsed<double> parse_real(std::string_view text);
// true/false, yes/no, on/off, 1/0, any letter case.
Parsed<bool> parse_bool(std::string_view text);

// Shortest text that parses back to the same double ("0.1", "5e-05", "400").
std::string format_real(double value);
// The text form of a value of the given type, as to_ini() writes it.
std::string format_value(const Value& value, KeyType type);

// Parses and validates `text` for `spec`. Throws UsageError naming the key, the bad value,
// the origin and what is allowed, e.g.
// "fleet.size: '0' is out of range (origin: command line); allowed: integer >= 1".
Value parse_value(const KeySpec& spec, std::string_view text, std::string_view origin);

// The problem with a typed value for `spec` (range, choices), or empty if it is allowed.
// Used to check declared defaults as well as parsed values.
std::string value_problem(const KeySpec& spec, const Value& value);

}  // namespace uavmarl::config
