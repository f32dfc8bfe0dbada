// Requests a web page in the operator's browser could make to a server without a token:
// a "simple" cross-site POST (text/plain or form-encoded, which needs no CORS preflight),
// a request from another origin, and DNS rebinding (a page of another domain whose name
// now resolves to 127.0.0.1: the browser sends that domain as Host). Each is refused
// and changes nothing; the server's own page, and clients naming it by a loopback name,
// are served as before.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/serve/http_client.h"
#include "tests/core/serve/test_server.h"

namespace uavmarl {
namespace {

using nlohmann::json;
using test::TestServer;

const char* kRequest = R"({"clinic": "CHU Brugmann", "urgency": "urgent"})";

class ServeCrossSite : public ::testing::Test {
 protected:
  ServeCrossSite()
      : server_(test::greedy_session(test::small_env(), test::quiet_settings()),
                test::quiet_settings()),
        client_("127.0.0.1", server_.port()) {}

  std::string own_origin() const { return "http://127.0.0.1:" + std::to_string(server_.port()); }

  // Sends METHOD PATH with HEADERS and expects STATUS and an error naming SAYS; the state
  // must not change.
  void expect_refused(const std::string& method, const std::string& path, const std::string& body,
                      const std::map<std::string, std::string>& headers, int status,
                      const std::string& says) {
    const std::string before = client_.get("/api/state").body;
    HttpClient other("127.0.0.1", server_.port());
    const HttpAnswer answer = other.request(method, path, body, headers);
    EXPECT_EQ(answer.status, status) << answer.body;
    EXPECT_NE(answer.body.find(says), std::string::npos) << answer.body;
    EXPECT_EQ(client_.get("/api/state").body, before);
  }

  TestServer server_;
  HttpClient client_;
};

TEST_F(ServeCrossSite, APostMustBeJson) {
  expect_refused("POST", "/api/control", R"({"action": "step"})", {{"Content-Type", "text/plain"}},
                 415, "Content-Type: application/json");
  expect_refused("POST", "/api/requests", "clinic=CHU+Brugmann&urgency=urgent",
                 {{"Content-Type", "application/x-www-form-urlencoded"}}, 415, "application/json");
  expect_refused("POST", "/api/requests", kRequest, {{"Content-Type", "multipart/form-data"}}, 415,
                 "application/json");
  expect_refused("POST", "/api/requests", kRequest, {{"Content-Type", "application/jsonx"}}, 415,
                 "application/json");
  // The media type is case-insensitive and may carry parameters.
  EXPECT_EQ(
      client_.post("/api/requests", kRequest, {{"Content-Type", "Application/JSON; charset=utf-8"}})
          .status,
      201);
}

TEST_F(ServeCrossSite, AnotherOriginIsRefused) {
  for (const std::string& origin :
       {std::string("http://evil.example"), std::string("http://127.0.0.1:1"),
        std::string("https://127.0.0.1:") + std::to_string(server_.port()), std::string("null")}) {
    expect_refused("POST", "/api/requests", kRequest, {{"Origin", origin}}, 403, "Origin");
  }
  EXPECT_EQ(client_.post("/api/requests", kRequest, {{"Origin", own_origin()}}).status, 201);
  // The page loaded as http://localhost:PORT sends that name in Host and Origin alike.
  const std::string port = std::to_string(server_.port());
  EXPECT_EQ(client_
                .post("/api/control", R"({"action": "pause"})",
                      {{"Origin", "http://localhost:" + port}, {"Host", "localhost:" + port}})
                .status,
            200);
  // A page of that name served elsewhere is another site, whatever Host it sends.
  expect_refused("POST", "/api/requests", kRequest,
                 {{"Origin", "http://localhost:" + port}, {"Host", "127.0.0.1:" + port}}, 403,
                 "Origin");
}

TEST_F(ServeCrossSite, AHostOfAnotherNameIsRefusedEvenForGets) {
  const std::string port = std::to_string(server_.port());
  for (const std::string path : {"/api/state", "/", "/api/replay"}) {
    expect_refused("GET", path, "", {{"Host", "rebind.evil.example:" + port}}, 403, "Host");
  }
  HttpClient stream("127.0.0.1", server_.port());  // a stream would never end: read raw
  stream.send_raw("GET /api/events HTTP/1.1\r\nHost: rebind.evil.example:" + port + "\r\n\r\n");
  const std::string answer = stream.read_until_closed(std::chrono::seconds(3));
  EXPECT_NE(answer.find("403 Forbidden"), std::string::npos) << answer;
  EXPECT_EQ(answer.find("event:"), std::string::npos) << answer;
  expect_refused("POST", "/api/requests", kRequest, {{"Host", "evil.example"}}, 403, "Host");
  const std::vector<std::string> own = {"127.0.0.1:" + port, "localhost:" + port, "LOCALHOST",
                                        "127.0.0.1", "[::1]:" + port};
  for (const std::string& host : own) {
    EXPECT_EQ(client_.request("GET", "/api/state", "", {{"Host", host}}).status, 200) << host;
  }
}

}  // namespace
}  // namespace uavmarl
