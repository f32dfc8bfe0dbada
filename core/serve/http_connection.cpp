#include "core/serve/http_connection.h"

#include <algorithm>
#include <array>
#include <boost/asio/write.hpp>

namespace uavmarl {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// Events a stream may have queued before it counts as stuck and is closed, whatever their
// size (serve.stream_queue_bytes bounds their bytes).
constexpr size_t kMaxQueuedEvents = 256;
// What a stream's upload is read into at a time: large, so that a client that keeps
// sending costs one wake-up per 16 kB (reading a byte per wake-up cost 89% of a core at
// 0.8 MB/s) until it passes serve.max_body_bytes and is dropped.
constexpr size_t kUploadChunkBytes = 16 << 10;

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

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
  if (r.status == 503) h += "Retry-After: 1\r\n";
  h += keep_alive ? "Connection: keep-alive\r\n\r\n" : "Connection: close\r\n\r\n";
  return h;
}

std::string header_value(const http::request<http::string_body>& message, http::field field) {
  const auto it = message.find(field);
  return it == message.end() ? std::string() : std::string(it->value());
}

}  // namespace

HttpConnection::HttpConnection(tcp::socket socket, const ServeSettings& settings, Routes& routes,
                               StatePublisher& publisher, std::shared_ptr<OpenConnections> open)
    : stream_(std::move(socket)),
      settings_(settings),
      timeout_(seconds(settings.timeout_s)),
      lifetime_(seconds(settings.connection_lifetime_s)),
      routes_(routes),
      publisher_(publisher),
      open_(std::move(open)),
      opened_(Clock::now()),
      events_(kMaxQueuedEvents, static_cast<size_t>(settings.stream_queue_bytes)),
      stream_timer_(stream_.get_executor()) {
  ++open_->count;
}

// Only the count: the routes and the publisher may be gone when the io_context that held
// the last handler is destroyed.
HttpConnection::~HttpConnection() {
  if (!closed_) --open_->count;
}

bool HttpConnection::send(std::shared_ptr<const std::string> event) {
  if (closed_) return false;
  if (!events_.push(std::move(event))) {  // a client too slow to keep up
    close();
    return false;
  }
  last_event_ = Clock::now();
  if (events_.size() == 1) write_event();
  return true;
}

void HttpConnection::read_request() {
  parser_.emplace();
  parser_->body_limit(static_cast<std::uint64_t>(settings_.max_body_bytes));
  stream_.expires_after(timeout_);
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](beast::error_code e, size_t) { self->on_read(e); });
}

void HttpConnection::on_read(beast::error_code error) {
  if (error == http::error::body_limit) {
    answer(error_response(413, "the body is over serve.max_body_bytes = " +
                                   std::to_string(settings_.max_body_bytes) + " bytes"),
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
  request.authorization = header_value(message, http::field::authorization);
  request.host = header_value(message, http::field::host);
  request.origin = header_value(message, http::field::origin);
  request.content_type = header_value(message, http::field::content_type);
  HttpResponse response = answer_for(request);
  const bool head = request.method == "HEAD";
  if (response.event_stream && !head) {
    if (publisher_.subscribers() >= static_cast<size_t>(settings_.max_streams)) {
      answer(error_response(503, "serve.max_streams = " + std::to_string(settings_.max_streams) +
                                     " event streams are open; try again later"),
             false);
      return;
    }
    start_event_stream();
    return;
  }
  answer(std::move(response), message.keep_alive() && !past_lifetime(), head);
}

// One request's answer; a failure inside is that request's 500, never the server's end.
HttpResponse HttpConnection::answer_for(const HttpRequest& request) {
  try {
    return routes_.handle(request);
  } catch (const std::exception& error) {
    return error_response(500, std::string("internal error: ") + error.what());
  }
}

// HEAD: the headers GET would send (its Content-Length included), without the body.
void HttpConnection::answer(HttpResponse response, bool keep_alive, bool head) {
  static const auto kEmpty = std::make_shared<const std::string>();
  const auto full = response.body ? response.body : kEmpty;
  header_ = response_header(response, full->size(), keep_alive);
  body_ = head ? kEmpty : full;
  stream_.expires_after(timeout_);
  const std::array<asio::const_buffer, 2> buffers{asio::buffer(header_), asio::buffer(*body_)};
  asio::async_write(stream_, buffers,
                    [self = shared_from_this(), keep_alive](beast::error_code e, size_t) {
                      if (e || !keep_alive) return self->close();
                      self->read_request();
                    });
}

// The connection becomes a stream of events; the body ends when either side closes.
void HttpConnection::start_event_stream() {
  stream_.expires_never();
  stream_opened_ = last_event_ = Clock::now();
  send(std::make_shared<const std::string>(status_line(200) +
                                           "Content-Type: text/event-stream\r\n"
                                           "Cache-Control: no-store\r\nConnection: close\r\n\r\n"));
  subscribed_ = true;
  publisher_.subscribe(shared_from_this());
  upload_.resize(kUploadChunkBytes);
  watch_upload();
  watch_stream_age();
}

// A stream client has nothing more to send: a read that ends means it went away, and
// one that keeps uploading is dropped once past serve.max_body_bytes.
void HttpConnection::watch_upload() {
  stream_.socket().async_read_some(
      asio::buffer(upload_), [self = shared_from_this()](beast::error_code e, size_t n) {
        self->uploaded_bytes_ += n;
        if (e || self->uploaded_bytes_ > static_cast<std::uint64_t>(self->settings_.max_body_bytes))
          return self->close();
        self->watch_upload();
      });
}

// Wakes when the stream would turn idle or old, whichever comes first, and closes it if
// it has; events that came meanwhile moved the idle end on.
void HttpConnection::watch_stream_age() {
  if (closed_) return;
  const auto now = Clock::now();
  const auto idle_end = last_event_ + seconds(settings_.stream_idle_s);
  const auto age_end = stream_opened_ + seconds(settings_.stream_lifetime_s);
  if (now >= idle_end || now >= age_end) return close();
  stream_timer_.expires_at(std::min(idle_end, age_end));
  stream_timer_.async_wait([self = shared_from_this()](beast::error_code e) {
    if (!e) self->watch_stream_age();
  });
}

void HttpConnection::write_event() {
  if (closed_ || events_.empty()) return;
  asio::async_write(stream_, asio::buffer(events_.front()),
                    [self = shared_from_this()](beast::error_code e, size_t) {
                      if (e || self->closed_) return self->close();  // close() cleared it
                      self->events_.pop();
                      self->write_event();
                    });
}

void HttpConnection::close() {
  if (closed_) return;
  closed_ = true;
  --open_->count;
  events_.clear();
  if (subscribed_) publisher_.unsubscribe(this);  // at once, not at the next broadcast
  stream_timer_.cancel();
  beast::error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
  stream_.socket().close(ignored);
}

}  // namespace uavmarl
