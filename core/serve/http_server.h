// The HTTP/1.1 server of `uavmarl serve` on Boost.Asio and Boost.Beast: accepts on the
// configured address and hands each connection to an HttpConnection (http_connection.h:
// requests, answers, event streams and their limits). It counts the open connections:
// beyond serve.max_connections a new one is answered 503 and closed, so a flood of
// clients (event streams that never end, say) cannot take every descriptor and leave
// later clients hanging. Everything runs on the thread that runs the io_context.
#pragma once

#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>

#include "core/serve/routes.h"
#include "core/serve/serve_keys.h"
#include "core/serve/state_publisher.h"

namespace uavmarl {

class HttpServer {
 public:
  // Binds and listens at once; throws UsageError naming serve.address and serve.port
  // when that fails (in use, not an address of this machine, a privileged port).
  HttpServer(boost::asio::io_context& io, const ServeSettings& settings, Routes& routes,
             StatePublisher& publisher);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::string address() const;
  int port() const;  // the bound port (serve.port 0 picks a free one)
  // Stops accepting; open connections end when the io_context stops.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavmarl
