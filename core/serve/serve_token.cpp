#include "core/serve/serve_token.h"

#include <boost/asio/ip/address.hpp>

#include "core/config/text_file.h"
#include "core/error.h"

namespace uavmarl {
namespace {

// Longer than any generated secret; a header line this long is still well within limits.
constexpr size_t kMaxTokenChars = 1024;

// A token must go into "Authorization: Bearer TOKEN" as it is: printable ASCII, no space.
void check_token(const std::string& token, const std::string& source) {
  if (token.empty()) {
    throw UsageError(source +
                     " holds no token; give a non-empty one (leaving every source out serves "
                     "without a token)");
  }
  if (token.size() > kMaxTokenChars) {
    throw UsageError(source + ": the token is longer than " + std::to_string(kMaxTokenChars) +
                     " characters");
  }
  for (const char c : token) {
    if (c <= ' ' || c > '~') {
      throw UsageError(source +
                       ": the token must be printable ASCII without spaces (it is sent as "
                       "'Authorization: Bearer TOKEN')");
    }
  }
}

std::string token_from_file(const std::string& path) {
  const std::string source = "--token-file '" + path + "'";
  const std::string text = config::read_text_file(path, "token file");
  const std::string token(config::trim(text, " \t\r\n"));
  check_token(token, source);
  return token;
}

}  // namespace

std::string serve_token(const TokenSources& sources) {
  const int given =
      (sources.option ? 1 : 0) + (sources.file ? 1 : 0) + (sources.environment ? 1 : 0);
  if (given > 1) {
    throw UsageError(std::string("give the token by one of --token, --token-file or ") +
                     kServeTokenVariable + ", not several");
  }
  if (sources.option) {
    check_token(*sources.option, "--token");
    return *sources.option;
  }
  if (sources.file) return token_from_file(*sources.file);
  if (sources.environment) {
    check_token(*sources.environment, kServeTokenVariable);
    return *sources.environment;
  }
  return {};
}

std::optional<std::string> exposure_warning(const std::string& address, bool has_token) {
  if (has_token) return std::nullopt;
  boost::system::error_code error;
  const auto parsed = boost::asio::ip::make_address(address, error);
  if (!error && parsed.is_loopback()) return std::nullopt;
  return "uavmarl: WARNING: serving on " + address +
         ", beyond loopback, without a token: anyone who can reach this port can steer the "
         "simulation. Give a token (--token-file FILE, " +
         kServeTokenVariable + " or --token) or serve on 127.0.0.1";
}

}  // namespace uavmarl
