// The endpoints of `uavmarl serve` (core/serve/API.md): which path and method does what,
// the checks against other sites (Host, Origin, Content-Type: request_guard.h), the token
// check on every POST, and the JSON errors (400, 401, 403, 404, 405, 409, 415). A request
// that is refused changes nothing; one that changes the simulation refreshes the
// published state at once, so the next GET and every event stream see it.
#pragma once

#include <string>

#include "core/serve/http_types.h"
#include "core/serve/request_guard.h"
#include "core/serve/serve_session.h"
#include "core/serve/state_publisher.h"

namespace uavmarl {

class Routes {
 public:
  // TOKEN empty: POSTs need none.
  Routes(ServeSession& session, StatePublisher& publisher, std::string token);

  // Where the server listens, once it is bound: the Host and Origin checks need the port.
  void serve_at(ServedSite site) { site_ = std::move(site); }

  HttpResponse handle(const HttpRequest& request);

 private:
  HttpResponse post(const HttpRequest& request, const std::string& path);

  ServeSession& session_;
  StatePublisher& publisher_;
  std::string token_;
  ServedSite site_;
};

// {"error": MESSAGE} with STATUS.
HttpResponse error_response(int status, const std::string& message);

}  // namespace uavmarl
