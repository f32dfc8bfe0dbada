// `uavmarl serve` as a user runs it: the bound address on one line of stdout, the API
// answering, SIGINT and SIGTERM ending it with exit code 130; bad options exit 2.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/serve/http_client.h"
#include "tests/core/serve/serve_log.h"
#include "tests/support/background_run.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::BackgroundRun;
using test::bound_port;
using test::read_text;
using test::run_uavmarl;
using test::ScratchDir;

// The port of the "serving ... at http://127.0.0.1:PORT/" line, or 0 before it appears.

class ServeCommandSignal : public ::testing::TestWithParam<int> {};

TEST_P(ServeCommandSignal, ServesUntilSignalledThenExits130) {
  ScratchDir dir;
  BackgroundRun run("serve --policy greedy --fleet 5 --port 0 --serve.steps_per_second 20",
                    dir.path());
  int port = 0;
  ASSERT_TRUE(
      run.wait_until([&] { return (port = bound_port(read_text(dir.file("background.log")))) > 0; },
                     std::chrono::seconds(30)))
      << read_text(dir.file("background.log"));
  HttpClient client("127.0.0.1", port);
  const auto state = nlohmann::json::parse(client.get("/api/state").body);
  EXPECT_EQ(state["uavs"].size(), 5u);
  EXPECT_EQ(run.signal_and_wait(GetParam()), 130);
  EXPECT_NE(read_text(dir.file("background.log")).find("stopped serving"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Serve, ServeCommandSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) {
                           return info.param == SIGINT ? "Sigint" : "Sigterm";
                         });

TEST(ServeCommand, BadOptionsExit2NamingThem) {
  const auto address = run_uavmarl("serve --serve.address localhost-ish --port 0 2>&1");
  EXPECT_EQ(address.exit_code, 2);
  EXPECT_NE(address.output.find("serve.address: 'localhost-ish' is not an IPv4 or IPv6 address"),
            std::string::npos)
      << address.output;
  const auto port = run_uavmarl("serve --port 70000 2>&1");
  EXPECT_EQ(port.exit_code, 2);
  EXPECT_NE(port.output.find("serve.port"), std::string::npos) << port.output;
  const auto policy = run_uavmarl("serve --policy clever --port 0 2>&1");
  EXPECT_EQ(policy.exit_code, 2);
  EXPECT_NE(policy.output.find("clever"), std::string::npos) << policy.output;
  const auto checkpoint = run_uavmarl("serve --checkpoint none.h5 --port 0 2>&1");
  EXPECT_EQ(checkpoint.exit_code, 2);
  EXPECT_NE(checkpoint.output.find("--checkpoint: 'none.h5' is not a file"), std::string::npos);
  const auto both = run_uavmarl("serve --replay x.h5 --policy random --port 0 2>&1");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.output.find("--replay plays recorded actions"), std::string::npos);
  const auto fleet = run_uavmarl("serve --replay x.h5 --fleet 5 --port 0 2>&1");
  EXPECT_EQ(fleet.exit_code, 2);
  EXPECT_NE(fleet.output.find("fleet.size was given (command line)"), std::string::npos)
      << fleet.output;
}

TEST(ServeCommand, APortInUseExits2) {
  ScratchDir dir;
  BackgroundRun first("serve --port 0", dir.path());
  int port = 0;
  ASSERT_TRUE(first.wait_until(
      [&] { return (port = bound_port(read_text(dir.file("background.log")))) > 0; },
      std::chrono::seconds(30)));
  const auto second = run_uavmarl("serve --port " + std::to_string(port) + " 2>&1");
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_NE(second.output.find("cannot listen there"), std::string::npos) << second.output;
  EXPECT_EQ(first.signal_and_wait(SIGINT), 130);
}

TEST(BenchServeCommand, PrintsLatenciesAndTheAchievedPace) {
  const auto r = run_uavmarl(
      "bench serve --fleet 4 --repeats 1 --bench.serve_requests 400 --bench.serve_connections 4 "
      "--bench.serve_seconds 0 --serve.steps_per_second 50 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* figure :
       {"get_state_p50", "get_state_p99", "post_request_p99", "requests/s", "live_sim_steps"}) {
    EXPECT_NE(r.output.find(figure), std::string::npos) << r.output;
  }
  const auto misplaced = run_uavmarl("bench env --checkpoint x.h5 2>&1");
  EXPECT_EQ(misplaced.exit_code, 2);
  EXPECT_NE(misplaced.output.find("--checkpoint is for the serve suite only"), std::string::npos);
}

}  // namespace
}  // namespace uavmarl
