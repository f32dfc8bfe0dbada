#include "core/serve/http_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <optional>
#include <stdexcept>

#include <unistd.h>

namespace uavmarl {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

}  // namespace

struct HttpClient::Impl {
  Impl(const std::string& h, int p, std::chrono::milliseconds t)
      : stream(io), host(h), port(p), timeout(t) {}

  void connect() {
    beast::error_code error;
    if (stream.socket().is_open()) stream.socket().close(error);
    buffer.clear();
    tcp::resolver resolver(io);
    const auto endpoints = resolver.resolve(host, std::to_string(port), error);
    if (!error) {
      asio::connect(stream.socket(), endpoints, error);
    }
    if (error) {
      throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port) + ": " +
                               error.message());
    }
    stream.socket().set_option(tcp::no_delay(true));
  }

  asio::io_context io;
  beast::tcp_stream stream;
  beast::flat_buffer buffer;
  std::string host;
  int port = 0;
  std::chrono::milliseconds timeout;
};

HttpClient::HttpClient(const std::string& host, int port, std::chrono::milliseconds timeout)
    : impl_(std::make_unique<Impl>(host, port, timeout)) {
  impl_->connect();
}

HttpClient::~HttpClient() {
  beast::error_code ignored;
  impl_->stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
}

HttpAnswer HttpClient::request(const std::string& method, const std::string& target,
                               const std::string& body,
                               const std::map<std::string, std::string>& headers) {
  http::request<http::string_body> req(http::string_to_verb(method), target, 11);
  if (req.method() == http::verb::unknown) req.method_string(method);
  // As a browser sends it: the name and the port (RFC 9110 section 7.2), which the
  // server's same-origin rule compares with the Origin.
  const bool ipv6 = impl_->host.find(':') != std::string::npos;
  req.set(http::field::host,
          (ipv6 ? "[" + impl_->host + "]" : impl_->host) + ":" + std::to_string(impl_->port));
  req.keep_alive(true);
  if (!body.empty() || method == "POST") {
    req.set(http::field::content_type, "application/json");  // HEADERS may name another
    req.body() = body;
    req.prepare_payload();
  }
  for (const auto& [name, value] : headers) req.set(name, value);
  auto& stream = impl_->stream;
  if (stream.socket().non_blocking()) stream.socket().non_blocking(false);  // raw readers set it
  beast::error_code error;
  std::optional<http::response_parser<http::string_body>> parser;
  // The server closes a kept-alive connection that idled past serve.timeout_s; as
  // browsers do, a request that finds its reused connection closed reconnects once.
  for (int attempt = 0; attempt < 2; ++attempt) {
    error = {};
    http::write(stream, req, error);
    parser.emplace();
    parser->body_limit(64 << 20);
    // Blocking: a stuck server stalls the caller (tests run under ctest's timeout).
    if (!error) http::read(stream, impl_->buffer, *parser, error);
    const bool closed_while_idle =
        attempt == 0 &&
        (error == http::error::end_of_stream || error == asio::error::connection_reset ||
         error == asio::error::broken_pipe || error == asio::error::eof);
    if (!closed_while_idle) break;
    impl_->connect();
  }
  if (error) throw std::runtime_error(method + " " + target + ": " + error.message());
  HttpAnswer answer;
  const auto& message = parser->get();
  answer.status = static_cast<int>(message.result_int());
  answer.body = message.body();
  for (const auto& field : message) {
    std::string name(field.name_string());
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    answer.headers[name] = std::string(field.value());
  }
  return answer;
}

void HttpClient::send_raw(const std::string& bytes) {
  beast::error_code error;
  asio::write(impl_->stream.socket(), asio::buffer(bytes), error);
  if (error) throw std::runtime_error("write: " + error.message());
}

namespace {

// One non-blocking read from SOCKET appended to RECEIVED; with nothing to read yet it waits
// 2 ms (a test client's polling: no busy loop) and says so. False once the peer closed or
// the read failed.
bool read_available(tcp::socket& socket, std::string& received) {
  socket.non_blocking(true);
  char chunk[4096];
  beast::error_code error;
  const size_t n = socket.read_some(asio::buffer(chunk), error);
  if (error == asio::error::would_block) {
    ::usleep(2000);
    return true;
  }
  if (error) return false;
  received.append(chunk, n);
  return true;
}

}  // namespace

bool HttpClient::read_until(const std::string& text, std::string& received,
                            std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Bytes a buffered read already took.
  if (impl_->buffer.size() > 0) {
    received += beast::buffers_to_string(impl_->buffer.data());
    impl_->buffer.consume(impl_->buffer.size());
  }
  while (received.find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (!read_available(impl_->stream.socket(), received)) {
      return received.find(text) != std::string::npos;
    }
  }
  return true;
}

std::string HttpClient::read_until_closed(std::chrono::milliseconds timeout) {
  std::string received;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!read_available(impl_->stream.socket(), received)) return received + "<closed>";
  }
  return received;
}

}  // namespace uavmarl
