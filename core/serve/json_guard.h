// What a request body must look like before the JSON parser sees it, and how a value the
// client sent is shown in an error message. The bodies of the API (core/serve/API.md) are
// flat objects of a few fields; the parser and the DOM it builds recurse once per nesting
// level and allocate per value, so a body of 72,000 '[' crashed the server and a 16 MB
// one left it holding half a gigabyte. The scan is one pass without allocation and
// refuses what no request needs: deep nesting, thousands of values, a NUL byte (the
// parser takes it for the end of the input and ignored what followed).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace uavmarl {

// Arrays and objects inside one another; the API's bodies nest 1 deep.
inline constexpr int kMaxJsonDepth = 16;
// Values (scalars, arrays and objects) in one body; the API's bodies hold at most 4.
inline constexpr std::size_t kMaxJsonValues = 1024;
// The longest text of a client's value an error message repeats.
inline constexpr std::size_t kMaxEchoedChars = 40;

// Why BODY must be refused before parsing (a 400), or nullopt when it may be parsed.
std::optional<std::string> json_shape_problem(std::string_view body);

// VALUE as an error message shows it, bounded in length: a number, boolean or null as
// written, a string quoted and cut after kMaxEchoedChars, an array or object by its kind
// and size only (never dumped: its text is as long and as deep as the client made it).
std::string describe_json_value(const nlohmann::json& value);

// 'TEXT' (a field name, a clinic's or an action's name as the client spelled it), cut
// after kMaxEchoedChars.
std::string quoted_text(std::string_view text);

}  // namespace uavmarl
