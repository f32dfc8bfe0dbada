// A small blocking HTTP/1.1 client on Boost.Beast, over one kept-alive connection: what
// the load test (load_test.h), `uavmarl bench serve` and the API tests use to talk to a
// running server as any other client would.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>

namespace uavmarl {

struct HttpAnswer {
  int status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // lower-case names
};

class HttpClient {
 public:
  // Connects to HOST:PORT; throws std::runtime_error when it cannot.
  HttpClient(const std::string& host, int port,
             std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));
  ~HttpClient();
  HttpClient(const HttpClient&) = delete;
  HttpClient& operator=(const HttpClient&) = delete;

  // Sends one request and reads the answer; throws std::runtime_error on a transport
  // error (the server closed, a timeout). HEADERS are set last: they replace the defaults
  // (Host, Content-Type: application/json), so tests can send what a browser would.
  HttpAnswer request(const std::string& method, const std::string& target,
                     const std::string& body = "",
                     const std::map<std::string, std::string>& headers = {});
  HttpAnswer get(const std::string& target) { return request("GET", target); }
  HttpAnswer post(const std::string& target, const std::string& body,
                  const std::map<std::string, std::string>& headers = {}) {
    return request("POST", target, body, headers);
  }

  // Raw access for the tests of slow and broken clients: writes BYTES as they are, and
  // reads whatever arrives until the server closes or TIMEOUT passes.
  void send_raw(const std::string& bytes);
  std::string read_until_closed(std::chrono::milliseconds timeout);
  // Reads from an event stream until TEXT has arrived (true) or TIMEOUT passed (false);
  // what arrived is appended to RECEIVED.
  bool read_until(const std::string& text, std::string& received,
                  std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavmarl
