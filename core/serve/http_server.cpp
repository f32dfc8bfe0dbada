#include "core/serve/http_server.h"

#include <array>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>

#include "core/error.h"
#include "core/serve/http_connection.h"

namespace uavmarl {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// A connection beyond serve.max_connections: answered 503 at once, then, its request
// unread, closed once the client closes or after kLingerTime. Closing at once with the
// request unread would reset the connection, and the client would lose the answer.
constexpr auto kLingerTime = std::chrono::seconds(1);

class Refusal : public std::enable_shared_from_this<Refusal> {
 public:
  Refusal(tcp::socket socket, int max_connections, std::shared_ptr<OpenConnections> refusing)
      : socket_(std::move(socket)), timer_(socket_.get_executor()), refusing_(std::move(refusing)) {
    ++refusing_->count;
    const std::string body =
        "{\"error\":\"serve.max_connections = " + std::to_string(max_connections) +
        " connections are open; try again later\"}";
    answer_ =
        "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\n"
        "Content-Length: " +
        std::to_string(body.size()) + "\r\nRetry-After: 1\r\nConnection: close\r\n\r\n" + body;
  }

  ~Refusal() {
    if (!closed_) --refusing_->count;
  }

  void start() {
    timer_.expires_after(kLingerTime);
    timer_.async_wait([self = shared_from_this()](beast::error_code) { self->close(); });
    asio::async_write(socket_, asio::buffer(answer_),
                      [self = shared_from_this()](beast::error_code e, size_t) {
                        if (e) return self->close();
                        beast::error_code ignored;
                        self->socket_.shutdown(tcp::socket::shutdown_send, ignored);
                        self->drain();
                      });
  }

 private:
  void drain() {
    socket_.async_read_some(asio::buffer(scratch_),
                            [self = shared_from_this()](beast::error_code e, size_t) {
                              if (e) return self->close();
                              self->drain();
                            });
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    --refusing_->count;
    beast::error_code ignored;
    timer_.cancel();
    socket_.close(ignored);
  }

  tcp::socket socket_;
  asio::steady_timer timer_;
  std::shared_ptr<OpenConnections> refusing_;
  bool closed_ = false;
  std::string answer_;
  std::array<char, 4096> scratch_{};
};

}  // namespace

struct HttpServer::Impl {
  Impl(asio::io_context& io, const ServeSettings& s, Routes& r, StatePublisher& p)
      : acceptor(io), retry(io), settings(s), routes(r), publisher(p) {}

  void accept() {
    acceptor.async_accept([this](beast::error_code error, tcp::socket socket) {
      if (error == asio::error::operation_aborted || !acceptor.is_open()) return;
      if (error) {  // out of descriptors, say: try again shortly rather than spin
        retry.expires_after(std::chrono::milliseconds(100));
        retry.async_wait([this](beast::error_code e) {
          if (!e) accept();
        });
        return;
      }
      // Answers go out whole in one write; Nagle's delay would only hold them back.
      beast::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      admit(std::move(socket));
      accept();
    });
  }

  // Within serve.max_connections a connection is served; beyond, refused with 503, and
  // beyond as many refusals lingering, closed without a word.
  void admit(tcp::socket socket) {
    if (open->count < settings.max_connections) {
      std::make_shared<HttpConnection>(std::move(socket), settings, routes, publisher, open)
          ->start();
    } else if (refusing->count < settings.max_connections) {
      std::make_shared<Refusal>(std::move(socket), settings.max_connections, refusing)->start();
    }
  }

  tcp::acceptor acceptor;
  asio::steady_timer retry;  // the next accept after a failed one
  std::shared_ptr<OpenConnections> open = std::make_shared<OpenConnections>();
  std::shared_ptr<OpenConnections> refusing = std::make_shared<OpenConnections>();
  ServeSettings settings;
  Routes& routes;
  StatePublisher& publisher;
};

HttpServer::HttpServer(asio::io_context& io, const ServeSettings& settings, Routes& routes,
                       StatePublisher& publisher)
    : impl_(std::make_unique<Impl>(io, settings, routes, publisher)) {
  const tcp::endpoint endpoint(asio::ip::make_address(settings.address),
                               static_cast<unsigned short>(settings.port));
  beast::error_code error;
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), error);
  if (!error) acceptor.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) acceptor.bind(endpoint, error);
  if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error) {
    throw UsageError("serve.address = " + settings.address +
                     ", serve.port = " + std::to_string(settings.port) + ": cannot listen there (" +
                     error.message() + ")");
  }
  impl_->accept();
}

HttpServer::~HttpServer() = default;

std::string HttpServer::address() const {
  return impl_->acceptor.local_endpoint().address().to_string();
}

int HttpServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void HttpServer::close() {
  beast::error_code ignored;
  impl_->acceptor.close(ignored);
}

}  // namespace uavmarl
