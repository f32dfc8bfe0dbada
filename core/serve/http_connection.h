// One client's connection to the `uavmarl serve` HTTP/1.1 server (http_server.h): reads
// requests with a body limit (413 beyond serve.max_body_bytes) and an idle limit (no
// complete request within serve.timeout_s: closed), hands them to the routes, writes the
// answers, and closes a kept-alive connection once it is serve.connection_lifetime_s old.
// GET /api/events turns it into a server-sent event stream, bounded as core/serve/API.md
// "Limits" says: serve.max_streams at once (503 beyond), closed when idle
// (serve.stream_idle_s without an event) or old (serve.stream_lifetime_s), when its
// unsent events pass serve.stream_queue_bytes, and when the client, which has nothing to
// send, uploads more than serve.max_body_bytes. Everything runs on the server's thread.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/serve/event_queue.h"
#include "core/serve/routes.h"
#include "core/serve/serve_keys.h"
#include "core/serve/state_publisher.h"

namespace uavmarl {

// The connections open now, which the server counts against serve.max_connections.
// Shared with every connection, so one that outlives the server still has it to leave.
struct OpenConnections {
  int count = 0;
};

class HttpConnection : public EventSink, public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(boost::asio::ip::tcp::socket socket, const ServeSettings& settings, Routes& routes,
                 StatePublisher& publisher, std::shared_ptr<OpenConnections> open);
  ~HttpConnection() override;

  void start() { read_request(); }
  bool send(std::shared_ptr<const std::string> event) override;

 private:
  using Clock = std::chrono::steady_clock;

  void read_request();
  void on_read(boost::beast::error_code error);
  HttpResponse answer_for(const HttpRequest& request);
  void answer(HttpResponse response, bool keep_alive, bool head = false);
  bool past_lifetime() const { return Clock::now() - opened_ >= lifetime_; }

  void start_event_stream();
  void watch_upload();
  void watch_stream_age();
  void write_event();
  void close();

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  const ServeSettings& settings_;
  Clock::duration timeout_;
  Clock::duration lifetime_;
  Routes& routes_;
  StatePublisher& publisher_;
  std::shared_ptr<OpenConnections> open_;
  Clock::time_point opened_;
  std::string header_;
  std::shared_ptr<const std::string> body_;

  // The event stream.
  EventQueue events_;
  boost::asio::steady_timer stream_timer_;  // checks idleness and age
  Clock::time_point stream_opened_;
  Clock::time_point last_event_;
  std::vector<char> upload_;  // what a stream client sends is read into it and dropped
  std::uint64_t uploaded_bytes_ = 0;
  bool subscribed_ = false;
  bool closed_ = false;
};

}  // namespace uavmarl
