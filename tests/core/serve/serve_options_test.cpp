// `uavmarl serve`'s limits and token sources on the command line: a clock speed outside
// [0.01, 1000] steps/s, an empty token, a token file or variable that holds none, two
// sources at once. Each exits 2 naming the option and what is allowed; the token from
// a file or from UAVMARL_SERVE_TOKEN guards the POSTs as --token does.
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdlib>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "core/serve/http_client.h"
#include "tests/core/serve/serve_log.h"
#include "tests/support/background_run.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::BackgroundRun;
using test::bound_port;
using test::read_text;
using test::run_shell;
using test::ScratchDir;

// The binary under a time limit: an option that is not refused makes it serve, and the
// limit ends it with 124 instead of hanging the test.
test::CommandResult serve_briefly(const std::string& arguments, const std::string& dir = ".",
                                  const std::string& environment = "") {
  return run_shell("cd '" + dir + "' && " + environment + " timeout 20 '" +
                   std::string(UAVMARL_BINARY) + "' serve --port 0 " + arguments + " 2>&1");
}

TEST(ServeOptions, AClockSpeedOutsideItsRangeExits2) {
  for (const char* speed : {"1e-300", "0.001", "1001", "0"}) {
    const auto r = serve_briefly(std::string("--serve.steps_per_second ") + speed);
    EXPECT_EQ(r.exit_code, 2) << speed << ": " << r.output;
    EXPECT_NE(r.output.find("serve.steps_per_second"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("0.01"), std::string::npos) << r.output;
  }
}

TEST(ServeOptions, AnEmptyOrMissingTokenExits2) {
  ScratchDir dir;
  const auto empty = serve_briefly("--token ''", dir.path());
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_NE(empty.output.find("--token"), std::string::npos) << empty.output;
  dir.write("blank.txt", "\n  \n");
  const auto blank = serve_briefly("--token-file blank.txt", dir.path());
  EXPECT_EQ(blank.exit_code, 2) << blank.output;
  EXPECT_NE(blank.output.find("blank.txt"), std::string::npos) << blank.output;
  const auto missing = serve_briefly("--token-file none.txt", dir.path());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.txt"), std::string::npos) << missing.output;
  const auto variable = serve_briefly("", dir.path(), "UAVMARL_SERVE_TOKEN=");
  EXPECT_EQ(variable.exit_code, 2) << variable.output;
  EXPECT_NE(variable.output.find("UAVMARL_SERVE_TOKEN"), std::string::npos) << variable.output;
  dir.write("token.txt", "abc\n");
  const auto both = serve_briefly("--token abc --token-file token.txt", dir.path());
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("one of"), std::string::npos) << both.output;
}

// The token from each source guards the POSTs.
void expect_guarded(const std::string& arguments, const std::string& token) {
  const ScratchDir dir;  // its own background.log
  BackgroundRun run("serve --port 0 --serve.start_paused true " + arguments, dir.path());
  int port = 0;
  ASSERT_TRUE(
      run.wait_until([&] { return (port = bound_port(read_text(dir.file("background.log")))) > 0; },
                     std::chrono::seconds(30)))
      << read_text(dir.file("background.log"));
  HttpClient client("127.0.0.1", port);
  EXPECT_EQ(client.post("/api/control", R"({"action": "pause"})").status, 401);
  EXPECT_EQ(
      client.post("/api/control", R"({"action": "pause"})", {{"Authorization", "Bearer " + token}})
          .status,
      200);
  EXPECT_EQ(run.signal_and_wait(SIGINT), 130);
}

TEST(ServeOptions, TheTokenComesFromAFileOrTheEnvironment) {
  const ScratchDir dir;
  const std::string file = dir.write("token.txt", "from-file-7\n");
  expect_guarded("--token-file '" + file + "'", "from-file-7");
  ::setenv("UAVMARL_SERVE_TOKEN", "from-env-8", 1);  // the child inherits it
  expect_guarded("", "from-env-8");
  ::unsetenv("UAVMARL_SERVE_TOKEN");
}

}  // namespace
}  // namespace uavmarl
