// Which requests a served simulation answers, against pages in the operator's browser
// (core/serve/API.md, "Limits"). A page of any site may send a "simple" POST (text/plain,
// a form) to 127.0.0.1 without a CORS preflight, and a page of a domain that re-resolves
// to 127.0.0.1 (DNS rebinding) is same-origin with the server for its browser, so it may
// even read the answers. The browser names the site in headers it does not let a page
// set: Host (the name the page used), Origin (the page's own site). So:
//   - Host, when sent, must name this server: a loopback name or address, the served
//     address, an address at all when serving on every interface (0.0.0.0, ::), or a name
//     of serve.allowed_hosts; with a port, the served port. A rebinding page sends its
//     own domain and is refused, for GETs too;
//   - Origin, when sent, must be http:// with such a host and the served port ("null",
//     another port, https are other sites);
//   - a POST must say Content-Type: application/json, which no page can send to another
//     site without a preflight the server never approves.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uavmarl {

struct ServedSite {
  std::string address;                     // serve.address
  int port = 0;                            // the bound port
  std::vector<std::string> allowed_hosts;  // serve.allowed_hosts, lower case
};

// serve.allowed_hosts ("a.example, b.example") as lower-case names.
std::vector<std::string> host_list(std::string_view comma_separated);

// Why a request with this Host header must be refused (403), or nullopt. HOST empty: the
// header was absent (an HTTP/1.0 client; every browser sends one). Its port is not checked:
// an SSH tunnel (ssh -L 9000:127.0.0.1:8080) or a container's port mapping makes the
// browser send its own local port, and the name alone is what stops DNS rebinding.
std::optional<std::string> host_problem(const ServedSite& site, std::string_view host);
// Why a request with this Origin header must be refused (403), or nullopt; empty: absent.
// An Origin must be `http://` with a name this server answers to and be the same origin as
// the request itself: the authority of HOST, the request's Host header (the served port
// when HOST is absent). A page of another port on the same machine is another site.
std::optional<std::string> origin_problem(const ServedSite& site, std::string_view origin,
                                          std::string_view host = "");
// Whether CONTENT_TYPE is application/json (any case, with parameters such as charset).
bool is_json_media_type(std::string_view content_type);

}  // namespace uavmarl
