#include "core/serve/http_server.h"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <deque>
#include <optional>

#include "core/error.h"

namespace uavmarl {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// Events a stream may have queued before it counts as stuck and is closed: a client that
// stopped reading must not make the server hold its events forever.
constexpr size_t kMaxQueuedEvents = 256;

std::string status_line(int status) {
  const auto reason = http::obsolete_reason(http::int_to_status(static_cast<unsigned>(status)));
  return "HTTP/1.1 " + std::to_string(status) + " " + std::string(reason) + "\r\n";
}

// The header of an answer; the body goes out as its own buffer, so a cached state is
// sent without a copy.
std::string response_header(const HttpResponse& r, size_t body_size, bool keep_alive) {
  std::string h = status_line(r.status);
  h += "Content-Type: " + r.content_type + "\r\n";
  h += "Content-Length: " + std::to_string(body_size) + "\r\n";
  h += "Cache-Control: no-store\r\n";
  if (!r.allow.empty()) h += "Allow: " + r.allow + "\r\n";
  h += keep_alive ? "Connection: keep-alive\r\n\r\n" : "Connection: close\r\n\r\n";
  return h;
}

class Connection : public EventSink, public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, const ServeSettings& settings, Routes& routes,
             StatePublisher& publisher)
      : stream_(std::move(socket)),
        timeout_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(settings.timeout_s))),
        max_body_bytes_(static_cast<std::uint64_t>(settings.max_body_bytes)),
        routes_(routes),
        publisher_(publisher) {}

  void start() { read_request(); }

  bool send(std::shared_ptr<const std::string> event) override {
    if (closed_) return false;
    if (queue_.size() >= kMaxQueuedEvents) {
      close();
      return false;
    }
    queue_.push_back(std::move(event));
    if (queue_.size() == 1) write_event();
    return true;
  }

 private:
  void read_request() {
    parser_.emplace();
    parser_->body_limit(max_body_bytes_);
    stream_.expires_after(timeout_);
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code e, size_t) { self->on_read(e); });
  }

  void on_read(beast::error_code error) {
    if (error == http::error::body_limit) {
      answer(error_response(413, "the body is over serve.max_body_bytes = " +
                                     std::to_string(max_body_bytes_) + " bytes"),
             false);
      return;
    }
    if (error == http::error::end_of_stream || error == beast::error::timeout ||
        error == asio::error::connection_reset || error == asio::error::operation_aborted) {
      close();
      return;
    }
    if (error) {
      answer(error_response(400, "malformed HTTP request: " + error.message()), false);
      return;
    }
    const auto& message = parser_->get();
    HttpRequest request;
    request.method = std::string(message.method_string());
    request.target = std::string(message.target());
    request.body = message.body();
    if (auto it = message.find(http::field::authorization); it != message.end())
      request.authorization = std::string(it->value());
    HttpResponse response = answer_for(request);
    const bool head = request.method == "HEAD";
    if (response.event_stream && !head) {
      start_event_stream();
      return;
    }
    answer(std::move(response), message.keep_alive(), head);
  }

  // One request's answer; a failure inside is that request's 500, never the server's end.
  HttpResponse answer_for(const HttpRequest& request) {
    try {
      return routes_.handle(request);
    } catch (const std::exception& error) {
      return error_response(500, std::string("internal error: ") + error.what());
    }
  }

  // HEAD: the headers GET would send (its Content-Length included), without the body.
  void answer(HttpResponse response, bool keep_alive, bool head = false) {
    static const auto kEmpty = std::make_shared<const std::string>();
    const auto full = response.body ? response.body : kEmpty;
    header_ = response_header(response, full->size(), keep_alive);
    body_ = head ? kEmpty : full;
    stream_.expires_after(timeout_);
    const std::array<asio::const_buffer, 2> buffers{asio::buffer(header_), asio::buffer(*body_)};
    asio::async_write(stream_, buffers,
                      [self = shared_from_this(), keep_alive](beast::error_code e, size_t) {
                        if (e || !keep_alive) {
                          self->close();
                          return;
                        }
                        self->read_request();
                      });
  }

  // The connection becomes a stream of events; the body ends when either side closes.
  void start_event_stream() {
    stream_.expires_never();
    header_ = status_line(200) +
              "Content-Type: text/event-stream\r\nCache-Control: no-store\r\n"
              "Connection: close\r\n\r\n";
    queue_.push_back(std::make_shared<const std::string>(header_));
    write_event();
    publisher_.subscribe(shared_from_this());
    watch_for_close();
  }

  // A stream client sends nothing more: a read that ends means it went away.
  void watch_for_close() {
    stream_.socket().async_wait(
        tcp::socket::wait_read, [self = shared_from_this()](beast::error_code e) {
          if (e) return self->close();
          char byte;
          beast::error_code read_error;
          const size_t n = self->stream_.socket().read_some(asio::buffer(&byte, 1), read_error);
          if (read_error || n == 0) return self->close();
          self->watch_for_close();
        });
  }

  void write_event() {
    if (closed_ || queue_.empty()) return;
    asio::async_write(stream_, asio::buffer(*queue_.front()),
                      [self = shared_from_this()](beast::error_code e, size_t) {
                        if (e || self->closed_) return self->close();  // close() cleared it
                        self->queue_.pop_front();
                        self->write_event();
                      });
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    queue_.clear();
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.socket().close(ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::chrono::steady_clock::duration timeout_;
  std::uint64_t max_body_bytes_;
  Routes& routes_;
  StatePublisher& publisher_;
  std::string header_;
  std::shared_ptr<const std::string> body_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  bool closed_ = false;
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
      std::make_shared<Connection>(std::move(socket), settings, routes, publisher)->start();
      accept();
    });
  }

  tcp::acceptor acceptor;
  asio::steady_timer retry;  // the next accept after a failed one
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
