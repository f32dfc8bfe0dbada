#include "core/serve/request_guard.h"

#include <algorithm>
#include <boost/asio/ip/address.hpp>
#include <cctype>
#include <charconv>

#include "core/serve/json_guard.h"

namespace uavmarl {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trimmed(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

// A Host header or an Origin's authority split into its name and its port (-1: none).
struct Authority {
  std::string name;  // lower case; an IPv6 address without its brackets
  int port = -1;
};

std::optional<Authority> split_authority(std::string_view text) {
  Authority a;
  std::string_view port;
  if (text.starts_with('[')) {
    const size_t close = text.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    a.name = lower(text.substr(1, close - 1));
    const std::string_view rest = text.substr(close + 1);
    if (!rest.empty() && (!rest.starts_with(':') || rest.size() == 1)) return std::nullopt;
    if (!rest.empty()) port = rest.substr(1);
  } else {
    const size_t colon = text.rfind(':');
    a.name = lower(text.substr(0, colon));
    if (colon != std::string_view::npos) {
      port = text.substr(colon + 1);
      if (port.empty()) return std::nullopt;
    }
  }
  if (a.name.empty()) return std::nullopt;
  if (!port.empty()) {
    const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), a.port);
    if (error != std::errc() || end != port.data() + port.size()) return std::nullopt;
  }
  return a;
}

std::optional<boost::asio::ip::address> address_of(const std::string& name) {
  boost::system::error_code error;
  const auto address = boost::asio::ip::make_address(name, error);
  if (error) return std::nullopt;
  return address;
}

// Whether NAME is one this server answers to (see the header).
bool names_this_server(const ServedSite& site, const std::string& name) {
  if (name == "localhost") return true;
  if (std::find(site.allowed_hosts.begin(), site.allowed_hosts.end(), name) !=
      site.allowed_hosts.end()) {
    return true;
  }
  const auto address = address_of(name);
  if (!address) return false;  // a domain name: only those above
  if (address->is_loopback()) return true;
  const auto served = address_of(site.address);
  if (!served) return false;
  return served->is_unspecified() || *served == *address;
}

}  // namespace

std::vector<std::string> host_list(std::string_view comma_separated) {
  std::vector<std::string> hosts;
  while (!comma_separated.empty()) {
    const size_t comma = comma_separated.find(',');
    const std::string_view one = trimmed(comma_separated.substr(0, comma));
    if (!one.empty()) hosts.push_back(lower(one));
    if (comma == std::string_view::npos) break;
    comma_separated.remove_prefix(comma + 1);
  }
  return hosts;
}

std::optional<std::string> host_problem(const ServedSite& site, std::string_view host) {
  host = trimmed(host);
  if (host.empty()) return std::nullopt;
  const auto authority = split_authority(host);
  const std::string refused = "Host " + quoted_text(host) + " does not name this server";
  const std::string fix = "; use http://127.0.0.1:" + std::to_string(site.port) +
                          "/ or add the name to serve.allowed_hosts";
  if (!authority || !names_this_server(site, authority->name)) return refused + fix;
  return std::nullopt;
}

std::optional<std::string> origin_problem(const ServedSite& site, std::string_view origin,
                                          std::string_view host) {
  origin = trimmed(origin);
  if (origin.empty()) return std::nullopt;
  const std::string refused = "a request from another site (Origin " + quoted_text(origin) +
                              ") is refused; only this server's own page may send requests";
  constexpr std::string_view kScheme = "http://";
  if (!lower(origin).starts_with(kScheme)) return refused;
  const auto authority = split_authority(origin.substr(kScheme.size()));
  if (!authority || !names_this_server(site, authority->name)) return refused;
  const int port = authority->port < 0 ? 80 : authority->port;
  // Same origin as the request: the Host the browser sent it to (through a tunnel, maybe),
  // or the served port when there is none.
  const auto requested = split_authority(trimmed(host));
  if (!requested) return port == site.port ? std::nullopt : std::optional(refused);
  const int requested_port = requested->port < 0 ? 80 : requested->port;
  if (requested->name != authority->name || requested_port != port) return refused;
  return std::nullopt;
}

bool is_json_media_type(std::string_view content_type) {
  const std::string_view media = trimmed(content_type.substr(0, content_type.find(';')));
  return lower(media) == "application/json";
}

}  // namespace uavmarl
