// The limits that keep clients from holding the server (core/serve/API.md, "Limits"):
// connections and event streams beyond their caps are answered 503 and closed, a closed
// stream frees its place at once (not at the next broadcast), a stream that is idle or
// old is closed, a kept-alive connection is closed after its lifetime, and a stream
// client that uploads is dropped.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/serve/http_client.h"
#include "tests/core/serve/test_server.h"

namespace uavmarl {
namespace {

using namespace std::chrono_literals;
using test::TestServer;

const char* kStreamRequest = "GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";

std::unique_ptr<TestServer> server_with(const ServeSettings& settings) {
  return std::make_unique<TestServer>(test::greedy_session(test::small_env(), settings), settings);
}

// Opens a stream on PORT and waits for its first event; false when it was refused.
bool open_stream(HttpClient& client, std::string& received) {
  client.send_raw(kStreamRequest);
  return client.read_until("event: state\ndata: ", received, 5s);
}

// Retries GET /api/state on fresh connections until one is not a 503: the server learns
// of a closed connection from its next read, a moment after the client closed.
int status_once_free(int port) {
  int status = 0;
  for (int i = 0; i < 200 && status != 200; ++i) {
    try {
      HttpClient c("127.0.0.1", port);
      status = c.get("/api/state").status;
    } catch (const std::exception&) {
      status = 0;
    }
    if (status != 200) std::this_thread::sleep_for(10ms);
  }
  return status;
}

TEST(ServeLimits, ConnectionsBeyondTheCapAre503) {
  ServeSettings settings = test::quiet_settings();
  settings.max_connections = 4;
  const auto server = server_with(settings);
  std::vector<std::unique_ptr<HttpClient>> held;
  for (int i = 0; i < 4; ++i) {
    held.push_back(std::make_unique<HttpClient>("127.0.0.1", server->port()));
    ASSERT_EQ(held.back()->get("/api/state").status, 200);
  }
  HttpClient extra("127.0.0.1", server->port());
  const HttpAnswer refused = extra.get("/api/state");
  EXPECT_EQ(refused.status, 503);
  EXPECT_NE(refused.body.find("serve.max_connections = 4"), std::string::npos) << refused.body;
  held.pop_back();
  EXPECT_EQ(status_once_free(server->port()), 200);
}

TEST(ServeLimits, StreamsBeyondTheCapAre503AndAClosedOneFreesItsPlaceAtOnce) {
  ServeSettings settings = test::quiet_settings();  // paused: nothing is broadcast
  settings.max_streams = 2;
  settings.timeout_s = 10;
  const auto server = server_with(settings);
  // Streams opened and closed, many times the cap, while nothing is broadcast.
  for (int i = 0; i < 10; ++i) {
    std::string received;
    bool opened = false;
    for (int attempt = 0; attempt < 100 && !opened; ++attempt) {
      if (attempt > 0) std::this_thread::sleep_for(10ms);
      HttpClient stream("127.0.0.1", server->port());  // closed at the end of the attempt
      received.clear();
      opened = open_stream(stream, received);
    }
    ASSERT_TRUE(opened) << "stream " << i << ": " << received;
  }
  std::this_thread::sleep_for(100ms);
  HttpClient first("127.0.0.1", server->port()), second("127.0.0.1", server->port());
  std::string received;
  ASSERT_TRUE(open_stream(first, received)) << received;
  ASSERT_TRUE(open_stream(second, received)) << received;
  HttpClient third("127.0.0.1", server->port());
  third.send_raw(kStreamRequest);
  const std::string answer = third.read_until_closed(5s);
  EXPECT_NE(answer.find("503 Service Unavailable"), std::string::npos) << answer;
  EXPECT_NE(answer.find("serve.max_streams = 2"), std::string::npos) << answer;
  EXPECT_TRUE(answer.ends_with("<closed>")) << answer;
}

TEST(ServeLimits, AnIdleOrOldStreamIsClosed) {
  ServeSettings settings = test::quiet_settings();  // paused: no events
  settings.stream_idle_s = 0.3;
  const auto idle_server = server_with(settings);
  HttpClient idle("127.0.0.1", idle_server->port());
  std::string received;
  ASSERT_TRUE(open_stream(idle, received));
  const auto opened = std::chrono::steady_clock::now();
  EXPECT_TRUE(idle.read_until_closed(5s).ends_with("<closed>"));
  EXPECT_LT(std::chrono::steady_clock::now() - opened, 3s);

  settings.start_paused = false;  // 50 steps/s: an event every 20 ms, never idle
  settings.stream_idle_s = 10;
  settings.stream_lifetime_s = 0.5;
  const auto busy_server = server_with(settings);
  HttpClient old("127.0.0.1", busy_server->port());
  received.clear();
  ASSERT_TRUE(open_stream(old, received));
  const std::string rest = old.read_until_closed(5s);
  EXPECT_TRUE(rest.ends_with("<closed>"));
  EXPECT_NE(rest.find("event: step"), std::string::npos);
}

TEST(ServeLimits, AKeptAliveConnectionIsClosedAfterItsLifetime) {
  ServeSettings settings = test::quiet_settings();
  settings.timeout_s = 10;
  settings.connection_lifetime_s = 0.4;
  const auto server = server_with(settings);
  HttpClient raw("127.0.0.1", server->port());
  const std::string get = "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  raw.send_raw(get);
  std::string received;
  ASSERT_TRUE(raw.read_until("Connection: keep-alive", received, 5s)) << received;
  std::this_thread::sleep_for(600ms);
  raw.send_raw(get);
  const std::string answer = raw.read_until_closed(5s);
  EXPECT_NE(answer.find("Connection: close"), std::string::npos) << answer;
  EXPECT_TRUE(answer.ends_with("<closed>")) << answer;
}

TEST(ServeLimits, AStreamClientThatUploadsIsDropped) {
  const auto server = server_with(test::quiet_settings());
  HttpClient stream("127.0.0.1", server->port());
  std::string received;
  ASSERT_TRUE(open_stream(stream, received));
  stream.send_raw(std::string(64 * 1024, 'x'));  // max_body_bytes = 1024 in these tests
  EXPECT_TRUE(stream.read_until_closed(5s).ends_with("<closed>"));
}

}  // namespace
}  // namespace uavmarl
