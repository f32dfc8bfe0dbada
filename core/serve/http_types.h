// The HTTP request and response as the routes see them (routes.h), free of Boost.Beast
// so that only http_server.cpp compiles Beast's headers.
#pragma once

#include <memory>
#include <string>

namespace uavmarl {

struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string target;  // path and query, e.g. "/api/state" or "/?step=12"
  std::string body;
  std::string authorization;  // the Authorization header, empty when absent
  std::string host;           // the Host header, empty when absent
  std::string origin;         // the Origin header, empty when absent
  std::string content_type;   // the Content-Type header, empty when absent
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::shared_ptr<const std::string> body;
  std::string allow;          // 405: the methods the path takes
  bool event_stream = false;  // GET /api/events: the connection becomes a server-sent stream
};

// One open server-sent event stream. send() queues an event (already framed as
// "event: ...\ndata: ...\n\n") and returns false once the stream is closed, so the hub
// drops it.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual bool send(std::shared_ptr<const std::string> event) = 0;
};

}  // namespace uavmarl
