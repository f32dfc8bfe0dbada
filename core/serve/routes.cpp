#include "core/serve/routes.h"

#include <array>
#include <string_view>

#include "core/embedded.h"
#include "core/serve/json_guard.h"
#include "core/serve/request_json.h"
#include "core/serve/state_json.h"

namespace uavmarl {
namespace {

struct Route {
  std::string_view path;
  std::string_view method;
};

// Every path the server knows, with its method: a known path asked with another method is
// 405 (with Allow), an unknown one 404.
constexpr std::array<Route, 9> kRoutes = {{{"/", "GET"},
                                           {"/index.html", "GET"},
                                           {"/app.js", "GET"},
                                           {"/style.css", "GET"},
                                           {"/api/state", "GET"},
                                           {"/api/events", "GET"},
                                           {"/api/replay", "GET"},
                                           {"/api/requests", "POST"},
                                           {"/api/control", "POST"}}};

std::shared_ptr<const std::string> shared_text(const char* text) {
  return std::make_shared<const std::string>(text);
}

HttpResponse page_file(std::string_view path) {
  static const auto html = shared_text(embedded::kServePageHtml);
  static const auto script = shared_text(embedded::kServePageJs);
  static const auto style = shared_text(embedded::kServePageCss);
  if (path == "/app.js") return {200, "text/javascript; charset=utf-8", script, "", false};
  if (path == "/style.css") return {200, "text/css; charset=utf-8", style, "", false};
  return {200, "text/html; charset=utf-8", html, "", false};
}

HttpResponse json_response(const ApiReply& reply) {
  return {reply.status, "application/json",
          std::make_shared<const std::string>(json_text(reply.body)), "", false};
}

std::string_view path_of(std::string_view target) { return target.substr(0, target.find('?')); }

const Route* find_route(std::string_view path) {
  for (const Route& r : kRoutes) {
    if (r.path == path) return &r;
  }
  return nullptr;
}

// Constant time in the token's length, so a wrong token's answer time tells nothing.
bool same_secret(std::string_view given, std::string_view expected) {
  if (given.size() != expected.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < given.size(); ++i)
    diff |= static_cast<unsigned char>(given[i] ^ expected[i]);
  return diff == 0;
}

}  // namespace

HttpResponse error_response(int status, const std::string& message) {
  return json_response(api_error(status, message));
}

Routes::Routes(ServeSession& session, StatePublisher& publisher, std::string token)
    : session_(session), publisher_(publisher), token_(std::move(token)) {}

HttpResponse Routes::handle(const HttpRequest& request) {
  if (auto problem = host_problem(site_, request.host)) return error_response(403, *problem);
  if (auto problem = origin_problem(site_, request.origin, request.host)) {
    return error_response(403, *problem);
  }
  const std::string path(path_of(request.target));
  const Route* route = find_route(path);
  if (!route) return error_response(404, "no such path '" + path + "'; see core/serve/API.md");
  const bool head = request.method == "HEAD" && route->method == "GET";
  if (request.method != route->method && !head) {
    HttpResponse r = error_response(405, "method " + request.method + " not allowed on " + path +
                                             "; use " + std::string(route->method));
    r.allow = route->method;
    return r;
  }
  if (route->method == "POST") return post(request, path);
  if (path == "/api/state") {
    return {200, "application/json", publisher_.state_text(), "", false};
  }
  if (path == "/api/events") return {200, "text/event-stream", nullptr, "", true};
  if (path == "/api/replay") return json_response(session_.replay_index());
  return page_file(path);
}

HttpResponse Routes::post(const HttpRequest& request, const std::string& path) {
  if (!token_.empty() && !same_secret(request.authorization, "Bearer " + token_)) {
    return error_response(401, request.authorization.empty()
                                   ? "this server needs a token: send 'Authorization: Bearer TOKEN'"
                                   : "wrong token");
  }
  if (!is_json_media_type(request.content_type)) {
    std::string message = "a POST must be sent with 'Content-Type: application/json'";
    if (!request.content_type.empty()) message += ", not " + quoted_text(request.content_type);
    return error_response(415, message);
  }
  auto parsed = parse_json_object(request.body);
  if (const auto* error = std::get_if<std::string>(&parsed)) return error_response(400, *error);
  const nlohmann::json& body = std::get<nlohmann::json>(parsed);
  const ApiReply reply = path == "/api/control" ? session_.control(body) : session_.request(body);
  if (reply.status < 300) publisher_.refresh();
  return json_response(reply);
}

}  // namespace uavmarl
