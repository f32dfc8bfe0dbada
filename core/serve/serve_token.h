// Where `uavmarl serve` takes the token every POST must carry (core/serve/API.md,
// "Limits"): --token TOKEN, --token-file FILE (one line; a token on the command
// line is visible to every user of the machine in the process list) or the variable
// UAVMARL_SERVE_TOKEN, at most one of them. A source that holds no token is refused: an
// empty --token used to turn the check off without a word. And the warning for a server
// that others can reach and anyone can drive.
#pragma once

#include <optional>
#include <string>

namespace uavmarl {

inline constexpr const char* kServeTokenVariable = "UAVMARL_SERVE_TOKEN";

struct TokenSources {
  std::optional<std::string> option{};       // --token
  std::optional<std::string> file{};         // --token-file
  std::optional<std::string> environment{};  // UAVMARL_SERVE_TOKEN, when set
};

// The token, or empty when no source is given (POSTs then need none). Throws UsageError
// naming the source for two sources, an empty token, a token with a space or control
// character (it must survive an HTTP header), or a file that cannot be read.
std::string serve_token(const TokenSources& sources);

// The warning for serving on ADDRESS without a token when that is beyond loopback (every
// interface, or an address of a network), or nullopt.
std::optional<std::string> exposure_warning(const std::string& address, bool has_token);

}  // namespace uavmarl
