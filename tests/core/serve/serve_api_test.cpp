// `uavmarl serve`'s API over real loopback sockets: every endpoint, every refusal (with
// the state compared before and after), the token, the body limit, a slow client, and the
// server-sent events. The server runs paused, so the state changes only when a test
// asks.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <thread>

#include "core/env/episode_metrics.h"
#include "core/serve/http_client.h"
#include "tests/core/serve/test_server.h"

namespace uavmarl {
namespace {

using nlohmann::json;
using test::TestServer;

json get_state(HttpClient& client) {
  const HttpAnswer answer = client.get("/api/state");
  EXPECT_EQ(answer.status, 200);
  return json::parse(answer.body);
}

class ServeApi : public ::testing::Test {
 protected:
  ServeApi()
      : server_(test::greedy_session(test::small_env(), test::quiet_settings()),
                test::quiet_settings()),
        client_("127.0.0.1", server_.port()) {}
  TestServer server_;
  HttpClient client_;
};

TEST_F(ServeApi, StateHoldsEveryPart) {
  const json s = get_state(client_);
  EXPECT_EQ(s["mode"], "live");
  EXPECT_EQ(s["step"], 0);
  EXPECT_EQ(s["mission_time_s"], 0.0);
  EXPECT_TRUE(s["paused"].get<bool>());
  EXPECT_EQ(s["grid"]["width"], 30);
  EXPECT_EQ(s["grid"]["cell_m"], 400.0);
  EXPECT_LT(s["grid"]["south"].get<double>(), s["grid"]["north"].get<double>());
  int depots = 0, clinics = 0;
  for (const json& f : s["facilities"]) {
    (f["kind"] == "depot" ? depots : clinics) += 1;
    EXPECT_TRUE(f["name"].is_string());
    EXPECT_EQ(f["cell"].size(), 2u);
    EXPECT_NEAR(f["lat"].get<double>(), 50.85, 0.1);
    if (f["kind"] == "clinic") {
      EXPECT_TRUE(f["inventory"].is_number());
    }
  }
  EXPECT_EQ(depots, 2);
  EXPECT_EQ(clinics, 6);
  ASSERT_EQ(s["uavs"].size(), 4u);
  for (const json& u : s["uavs"]) {
    for (const char* key : {"id", "cell", "lat", "lon", "payload", "battery_wh", "battery_fraction",
                            "task", "target", "trail"}) {
      EXPECT_TRUE(u.contains(key)) << key;
    }
    // A UAV's lat/lon is its cell's centre: inside the grid's box.
    EXPECT_GT(u["lat"].get<double>(), s["grid"]["south"].get<double>());
    EXPECT_LT(u["lon"].get<double>(), s["grid"]["east"].get<double>());
  }
  EXPECT_TRUE(s["tasks"].is_array());
  // The metric names are those of the result files.
  EpisodeMetrics m;
  for_each_metric_field(m, [&](const auto& name, auto&) {
    EXPECT_TRUE(s["metrics"].contains(std::string(name))) << name;
  });
}

TEST_F(ServeApi, PageAndItsFilesAreServedWithoutExternalReferences) {
  const HttpAnswer page = client_.get("/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_NE(page.body.find("<svg id=\"map\""), std::string::npos);
  const HttpAnswer script = client_.get("/app.js");
  EXPECT_EQ(script.status, 200);
  EXPECT_EQ(script.headers.at("content-type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(client_.get("/style.css").status, 200);
  for (const std::string* body : {&page.body, &script.body}) {
    // The SVG namespace is a name, not a fetch; nothing else may point off the server.
    std::string rest = *body;
    for (size_t at = rest.find("http://www.w3.org/2000/svg"); at != std::string::npos;
         at = rest.find("http://www.w3.org/2000/svg")) {
      rest.erase(at, 26);
    }
    EXPECT_EQ(rest.find("http://"), std::string::npos);
    EXPECT_EQ(rest.find("https://"), std::string::npos);
  }
}

TEST_F(ServeApi, ARequestEntersAsATaskWithItsClassDeadline) {
  const HttpAnswer answer =
      client_.post("/api/requests", R"({"clinic": "CHU Brugmann", "urgency": "critical"})");
  ASSERT_EQ(answer.status, 201) << answer.body;
  const json created = json::parse(answer.body);
  const int id = created["id"];
  const json s = get_state(client_);
  ASSERT_EQ(s["tasks"].size(), 1u);
  const json& task = s["tasks"][0];
  EXPECT_EQ(task["id"], id);
  EXPECT_EQ(task["target"]["name"], "CHU Brugmann");
  EXPECT_EQ(task["urgency"], "critical");
  EXPECT_EQ(task["status"], "pending");
  EXPECT_TRUE(task["holder"].is_null());
  const EnvConfig env = test::small_env();
  EXPECT_EQ(task["deadline_step"].get<int>() - task["created_step"].get<int>(),
            env.deadline(Urgency::kCritical));
  EXPECT_EQ(task["remaining_steps"], env.deadline(Urgency::kCritical));
  EXPECT_EQ(s["metrics"]["created_critical"], 1);
  // The next steps play it: a greedy UAV takes it.
  ASSERT_EQ(client_.post("/api/control", R"({"action": "step", "steps": 30})").status, 200);
  const json later = get_state(client_);
  EXPECT_EQ(later["step"], 30);
  EXPECT_GE(later["metrics"]["pickups"].get<int>(), 1);
}

struct Refusal {
  const char* name;
  const char* method;
  const char* path;
  std::string body;
  int status;
  const char* says;  // a piece of the error message
};

// ctest lists a case by its name, not by its bytes.
void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

std::vector<Refusal> refusals() {
  return {
      {"MalformedJson", "POST", "/api/requests", R"({"clinic": )", 400, "not valid JSON"},
      {"NotAnObject", "POST", "/api/requests", R"(["CHU Brugmann"])", 400, "JSON object"},
      {"EmptyBody", "POST", "/api/requests", "", 400, "not valid JSON"},
      {"UnknownClinic", "POST", "/api/requests", R"({"clinic": "Nowhere", "urgency": "urgent"})",
       400, "clinics are: CHU Saint-Pierre"},
      {"UnknownUrgency", "POST", "/api/requests",
       R"({"clinic": "CHU Brugmann", "urgency": "soon"})", 400, "critical, urgent, standard"},
      {"ClinicOfWrongType", "POST", "/api/requests", R"({"clinic": 3, "urgency": "urgent"})", 400,
       "'clinic' must be a string"},
      {"UrgencyOfWrongType", "POST", "/api/requests", R"({"clinic": "CHU Brugmann", "urgency": 1})",
       400, "'urgency' must be a string"},
      {"MissingUrgency", "POST", "/api/requests", R"({"clinic": "CHU Brugmann"})", 400,
       "missing field 'urgency'"},
      {"UnknownField", "POST", "/api/requests",
       R"({"clinic": "CHU Brugmann", "urgency": "urgent", "x": 1})", 400, "unknown field 'x'"},
      {"UnknownAction", "POST", "/api/control", R"({"action": "fly"})", 400,
       "actions are: pause, resume, step, reset"},
      {"ActionOfWrongType", "POST", "/api/control", R"({"action": 5})", 400,
       "'action' must be a string"},
      {"StepsZero", "POST", "/api/control", R"({"action": "step", "steps": 0})", 400,
       "'steps' must be in [1, "},
      {"StepsText", "POST", "/api/control", R"({"action": "step", "steps": "3"})", 400,
       "'steps' must be an integer"},
      {"StepsReal", "POST", "/api/control", R"({"action": "step", "steps": 2.5})", 400,
       "'steps' must be an integer"},
      {"NegativeSeed", "POST", "/api/control", R"({"action": "reset", "seed": -1})", 400,
       "'seed' must be a non-negative integer"},
      {"FieldOfAnotherAction", "POST", "/api/control", R"({"action": "pause", "steps": 2})", 400,
       "unknown field 'steps' for action 'pause'"},
      {"UnknownPath", "GET", "/api/nothing", "", 404, "no such path"},
      {"GetOnPostPath", "GET", "/api/requests", "", 405, "use POST"},
      {"PostOnGetPath", "POST", "/api/state", "{}", 405, "use GET"},
      {"DeleteState", "DELETE", "/api/state", "", 405, "not allowed"},
      {"ReplayOfALiveServer", "GET", "/api/replay", "", 404, "no replay"},
      {"BodyOverTheLimit", "POST", "/api/requests",
       R"({"clinic": ")" + std::string(2000, 'x') + R"(", "urgency": "urgent"})", 413,
       "serve.max_body_bytes = 1024"},
  };
}

class ServeRefusal : public ServeApi, public ::testing::WithParamInterface<Refusal> {};

TEST_P(ServeRefusal, AnswersAJsonErrorAndChangesNothing) {
  const Refusal& r = GetParam();
  ASSERT_EQ(client_.post("/api/requests", R"({"clinic": "CHU Saint-Pierre", "urgency": "urgent"})")
                .status,
            201);
  const std::string before = client_.get("/api/state").body;
  HttpClient other("127.0.0.1", server_.port());  // 413 closes its connection
  const HttpAnswer answer = other.request(r.method, r.path, r.body);
  EXPECT_EQ(answer.status, r.status) << answer.body;
  EXPECT_EQ(answer.headers.at("content-type"), "application/json");
  const json error = json::parse(answer.body);
  ASSERT_TRUE(error.contains("error")) << answer.body;
  EXPECT_NE(error["error"].get<std::string>().find(r.says), std::string::npos) << answer.body;
  if (r.status == 405) {
    EXPECT_FALSE(answer.headers.at("allow").empty());
  }
  EXPECT_EQ(client_.get("/api/state").body, before);
}

INSTANTIATE_TEST_SUITE_P(Serve, ServeRefusal, ::testing::ValuesIn(refusals()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(ServeApi, MoreThanMaxActiveTasksIsAConflict) {
  const int max_active = test::small_env().max_active;
  for (int i = 0; i < max_active; ++i) {
    ASSERT_EQ(client_.post("/api/requests", R"({"clinic": "CHU Brugmann", "urgency": "standard"})")
                  .status,
              201);
  }
  const std::string before = client_.get("/api/state").body;
  const HttpAnswer answer =
      client_.post("/api/requests", R"({"clinic": "CHU Brugmann", "urgency": "standard"})");
  EXPECT_EQ(answer.status, 409);
  EXPECT_NE(answer.body.find("tasks.max_active = " + std::to_string(max_active)),
            std::string::npos);
  EXPECT_EQ(client_.get("/api/state").body, before);
}

TEST_F(ServeApi, ControlPausesResumesStepsAndResets) {
  ASSERT_EQ(client_.post("/api/control", R"({"action": "step", "steps": 7})").status, 200);
  json s = get_state(client_);
  EXPECT_EQ(s["step"], 7);
  EXPECT_NEAR(s["mission_time_s"].get<double>(), 7 * 8.0, 1e-9);
  EXPECT_TRUE(s["paused"].get<bool>());
  // The trail holds the recent cells, the current one last.
  for (const json& u : s["uavs"]) EXPECT_EQ(u["trail"].back(), u["cell"]);

  ASSERT_EQ(client_.post("/api/control", R"({"action": "resume"})").status, 200);
  for (int i = 0; i < 500 && get_state(client_)["step"].get<int>() < 12; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GE(get_state(client_)["step"].get<int>(), 12);
  ASSERT_EQ(client_.post("/api/control", R"({"action": "pause"})").status, 200);
  const int paused_at = get_state(client_)["step"];
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(get_state(client_)["step"], paused_at);

  ASSERT_EQ(client_.post("/api/control", R"({"action": "reset", "seed": 42})").status, 200);
  s = get_state(client_);
  EXPECT_EQ(s["step"], 0);
  EXPECT_EQ(s["seed"], "42");
  EXPECT_EQ(s["episode"], 1);
}

TEST_F(ServeApi, SameSeedSameEpisode) {
  ASSERT_EQ(client_.post("/api/control", R"({"action": "reset", "seed": 9})").status, 200);
  ASSERT_EQ(client_.post("/api/control", R"({"action": "step", "steps": 40})").status, 200);
  json first = get_state(client_);
  ASSERT_EQ(client_.post("/api/control", R"({"action": "reset", "seed": 9})").status, 200);
  ASSERT_EQ(client_.post("/api/control", R"({"action": "step", "steps": 40})").status, 200);
  json second = get_state(client_);
  first.erase("episode");
  second.erase("episode");
  first.erase("steps_played");
  second.erase("steps_played");
  EXPECT_EQ(first, second);
}

TEST_F(ServeApi, ASlowClientIsDisconnected) {
  HttpClient slow("127.0.0.1", server_.port());
  slow.send_raw("GET /api/sta");  // and nothing more
  // serve.timeout_s = 0.3 here; the read gives up long after that.
  EXPECT_EQ(slow.read_until_closed(std::chrono::milliseconds(5000)), "<closed>");
  // Others are served meanwhile and after.
  EXPECT_EQ(client_.get("/api/state").status, 200);
}

TEST_F(ServeApi, ASilentOrHalfSentClientIsDisconnected) {
  HttpClient silent("127.0.0.1", server_.port());  // connects and sends nothing
  HttpClient half_body("127.0.0.1", server_.port());
  half_body.send_raw(
      "POST /api/requests HTTP/1.1\r\nHost: localhost\r\nContent-Length: 100\r\n\r\n{\"clinic\"");
  EXPECT_EQ(silent.read_until_closed(std::chrono::milliseconds(5000)), "<closed>");
  EXPECT_EQ(half_body.read_until_closed(std::chrono::milliseconds(5000)), "<closed>");
  EXPECT_EQ(get_state(client_)["tasks"].size(), 0u);  // the half request changed nothing
}

TEST_F(ServeApi, MalformedHttpIsRefused) {
  HttpClient broken("127.0.0.1", server_.port());
  broken.send_raw("THIS IS NOT HTTP\r\n\r\n");
  const std::string answer = broken.read_until_closed(std::chrono::milliseconds(5000));
  EXPECT_NE(answer.find("400 Bad Request"), std::string::npos) << answer;
}

TEST_F(ServeApi, APathOfInvalidUtf8IsANotFoundAndTheServerGoesOn) {
  HttpClient raw("127.0.0.1", server_.port());
  raw.send_raw("GET /\xff\xfe HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  const std::string answer = raw.read_until_closed(std::chrono::milliseconds(5000));
  EXPECT_NE(answer.find("404 Not Found"), std::string::npos) << answer;
  EXPECT_NE(answer.find("\"error\""), std::string::npos) << answer;
  EXPECT_EQ(client_.get("/api/state").status, 200);  // still serving
}

TEST_F(ServeApi, HeadSendsGetsHeadersWithoutTheBodyAndOpensNoStream) {
  const auto get = client_.get("/api/state");
  HttpClient head("127.0.0.1", server_.port());
  head.send_raw("HEAD /api/state HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  const std::string headers = head.read_until_closed(std::chrono::milliseconds(5000));
  EXPECT_NE(headers.find("200 OK"), std::string::npos) << headers;
  EXPECT_NE(headers.find("Content-Length: " + std::to_string(get.body.size()) + "\r\n"),
            std::string::npos)
      << headers;
  EXPECT_TRUE(headers.ends_with("\r\n\r\n") || headers.ends_with("\r\n\r\n<closed>"))
      << "a body followed the headers:\n"
      << headers;
  HttpClient raw("127.0.0.1", server_.port());
  raw.send_raw("HEAD /api/events HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  const std::string answer = raw.read_until_closed(std::chrono::milliseconds(5000));
  EXPECT_NE(answer.find("200 OK"), std::string::npos) << answer;
  EXPECT_EQ(answer.find("event:"), std::string::npos) << answer;  // headers only, then closed
}

TEST_F(ServeApi, EventsDeliverTheStateThenOneDeltaPerStep) {
  HttpClient stream("127.0.0.1", server_.port());
  stream.send_raw("GET /api/events HTTP/1.1\r\nHost: localhost\r\n\r\n");
  std::string received;
  ASSERT_TRUE(stream.read_until("event: state\ndata: ", received, std::chrono::seconds(5)));
  ASSERT_TRUE(stream.read_until("\n\n", received, std::chrono::seconds(5)));
  EXPECT_NE(received.find("text/event-stream"), std::string::npos);
  received.clear();
  ASSERT_EQ(client_.post("/api/control", R"({"action": "step", "steps": 1})").status, 200);
  ASSERT_TRUE(stream.read_until("event: step\ndata: ", received, std::chrono::seconds(5)));
  ASSERT_TRUE(stream.read_until("\n\n", received, std::chrono::seconds(5)));
  const size_t data = received.find("data: ") + 6;
  const json delta = json::parse(received.substr(data, received.find("\n\n", data) - data));
  EXPECT_EQ(delta["step"], 1);
  EXPECT_FALSE(delta.contains("grid"));  // fixed for the episode: never resent
  EXPECT_TRUE(delta["uavs"].is_array());
  // The delta applied to the old state is the new state.
  const json now = get_state(client_);
  for (const json& u : delta["uavs"]) EXPECT_EQ(u, now["uavs"][u["id"].get<int>()]);
  EXPECT_EQ(delta["tasks"], now["tasks"]);
}

TEST(ServeToken, GuardsEveryPostButNoGet) {
  TestServer server(test::greedy_session(test::small_env(), test::quiet_settings()),
                    test::quiet_settings(), "s3cret");
  HttpClient client("127.0.0.1", server.port());
  const std::string before = client.get("/api/state").body;
  const std::string body = R"({"clinic": "CHU Brugmann", "urgency": "urgent"})";
  EXPECT_EQ(client.post("/api/requests", body).status, 401);
  EXPECT_EQ(client.post("/api/control", R"({"action": "resume"})").status, 401);
  EXPECT_EQ(client.post("/api/requests", body, {{"Authorization", "Bearer wrong"}}).status, 401);
  EXPECT_EQ(client.get("/api/state").body, before);
  EXPECT_EQ(client.post("/api/requests", body, {{"Authorization", "Bearer s3cret"}}).status, 201);
}

TEST(ServeEpisodeEnd, ResetsWithTheNextSeedOrPauses) {
  EnvConfig env = test::small_env();
  env.max_steps = 5;
  ServeSettings settings = test::quiet_settings();
  settings.seed = 3;
  {
    TestServer server(test::greedy_session(env, settings), settings);
    HttpClient client("127.0.0.1", server.port());
    ASSERT_EQ(client.post("/api/control", R"({"action": "step", "steps": 9})").status, 200);
    json s = get_state(client);
    EXPECT_EQ(s["step"], 5);  // step stops at the episode's end
    EXPECT_TRUE(s["done"].get<bool>());
    EXPECT_TRUE(s["end"]["truncated"].get<bool>());
    EXPECT_EQ(
        client.post("/api/requests", R"({"clinic": "CHU Brugmann", "urgency": "urgent"})").status,
        409);
    ASSERT_EQ(client.post("/api/control", R"({"action": "resume"})").status, 200);
    for (int i = 0; i < 500 && get_state(client)["episode"] == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    s = get_state(client);
    EXPECT_EQ(s["episode"], 1);
    EXPECT_EQ(s["seed"], "4");
  }
  settings.episode_end = EpisodeEnd::kPause;
  settings.start_paused = false;
  TestServer server(test::greedy_session(env, settings), settings);
  HttpClient client("127.0.0.1", server.port());
  json s;
  for (int i = 0; i < 500 && !(s = get_state(client))["paused"].get<bool>(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(s["paused"].get<bool>());
  EXPECT_TRUE(s["done"].get<bool>());
  EXPECT_EQ(s["episode"], 0);
}

}  // namespace
}  // namespace uavmarl
