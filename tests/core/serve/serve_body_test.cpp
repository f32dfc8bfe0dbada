// Hostile request bodies over real sockets: nesting deep enough to crash a recursive
// serialiser, thousands of values, a value whose text is as long as the body, bytes after
// a NUL, a clock speed whose period overflows. Each is a 400 with a short message that
// describes the value instead of repeating it, the state does not change, and the server
// goes on serving.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/serve/http_client.h"
#include "tests/core/serve/test_server.h"

namespace uavmarl {
namespace {

using nlohmann::json;
using test::TestServer;

// An error message must stay readable: one line, not the client's value.
constexpr size_t kShortMessage = 200;

ServeSettings large_body_settings() {
  ServeSettings s = test::quiet_settings();
  s.max_body_bytes = 1 << 20;
  return s;
}

class ServeBody : public ::testing::Test {
 protected:
  ServeBody()
      : server_(test::greedy_session(test::small_env(), large_body_settings()),
                large_body_settings()),
        client_("127.0.0.1", server_.port()) {}

  // POSTs BODY to /api/control and expects a 400 whose message holds SAYS and is short;
  // the state must not change and the server must still answer.
  void expect_refused(const std::string& body, const std::string& says) {
    const std::string before = client_.get("/api/state").body;
    HttpClient other("127.0.0.1", server_.port());
    const HttpAnswer answer = other.post("/api/control", body);
    EXPECT_EQ(answer.status, 400) << answer.body.substr(0, kShortMessage);
    const json error = json::parse(answer.body, nullptr, false);
    ASSERT_TRUE(error.is_object() && error.contains("error")) << answer.body.substr(0, 200);
    const std::string message = error["error"];
    EXPECT_NE(message.find(says), std::string::npos) << message.substr(0, kShortMessage);
    EXPECT_LT(message.size(), kShortMessage) << message.substr(0, kShortMessage);
    EXPECT_EQ(client_.get("/api/state").body, before);
  }

  TestServer server_;
  HttpClient client_;
};

std::string nested(const std::string& field, int depth) {
  return R"({"action": "step", ")" + field + "\": " + std::string(depth, '[') +
         std::string(depth, ']') + "}";
}

TEST_F(ServeBody, DeepNestingIsRefusedBeforeParsing) {
  // 72,000 levels crashed the server when the message dumped the value.
  expect_refused(nested("steps", 72000), "deeper than");
  expect_refused(
      R"({"action": "reset", "seed": )" + std::string(72000, '[') + std::string(72000, ']') + "}",
      "deeper than");
  expect_refused(R"({"action": "speed", "steps_per_second": )" + std::string(72000, '{') + "}",
                 "deeper than");
  // Brackets inside a string are text, not nesting.
  expect_refused(R"({"action": "step", "steps": ")" + std::string(5000, '[') + "\"}",
                 "must be an integer");
}

TEST_F(ServeBody, AWrongValueIsDescribedNotRepeated) {
  std::string many = "[[";
  for (int i = 0; i < 500; ++i) many += (i ? ",1" : "1");
  many += "]]";
  expect_refused(R"({"action": "step", "steps": )" + many + "}", "an array of 1 value");
  expect_refused(R"({"action": "step", "steps": ")" + std::string(5000, 'x') + "\"}",
                 "(5000 bytes)");
  expect_refused(R"({"action": "reset", "seed": {"a": [1, 2, 3]}})", "an object of 1 field");
  expect_refused(R"({"action": "speed", "steps_per_second": [1, 2, 3]})", "an array of 3 values");
}

TEST_F(ServeBody, ThousandsOfValuesAreRefused) {
  std::string many = "[0";
  for (int i = 0; i < 5000; ++i) many += ",0";
  expect_refused(R"({"action": "step", "steps": )" + many + "]}", "more than 1024 JSON values");
}

TEST_F(ServeBody, NothingButWhitespaceMayFollowTheValue) {
  expect_refused(std::string("{\"action\": \"step\"}\0 not json", 28), "NUL byte");
  expect_refused(std::string("{\"action\": \"step\"}\0", 19), "NUL byte");
  expect_refused(R"({"action": "step"} x)", "not valid JSON");
  EXPECT_EQ(client_.post("/api/control", "{\"action\": \"step\"} \r\n\t").status, 200);
}

TEST_F(ServeBody, ASpeedOutsideTheClockRangeIsRefused) {
  // 1e-11 steps/s overflowed the conversion of its period to the clock's nanoseconds.
  expect_refused(R"({"action": "speed", "steps_per_second": 1e-11})", "[0.01, 1000]");
  expect_refused(R"({"action": "speed", "steps_per_second": 0.001})", "[0.01, 1000]");
  expect_refused(R"({"action": "speed", "steps_per_second": 1001})", "[0.01, 1000]");
  EXPECT_EQ(client_.post("/api/control", R"({"action": "speed", "steps_per_second": 0.01})").status,
            200);
  EXPECT_EQ(client_.post("/api/control", R"({"action": "speed", "steps_per_second": 1000})").status,
            200);
}

}  // namespace
}  // namespace uavmarl
