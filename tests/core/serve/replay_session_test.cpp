// Replay of recorded episodes (uavmarl serve --replay): the session re-simulates what
// `uavmarl eval --record K` wrote and lands on the recorded positions at every step;
// seek, step, play and the episode chooser; refusals change nothing; files without
// recordings or whose recordings do not match are refused with exit code 2.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/registry_setup.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/file.h"
#include "core/serve/http_client.h"
#include "core/serve/replay_session.h"
#include "core/serve/serve_keys.h"
#include "tests/core/serve/recorded_replay.h"
#include "tests/core/serve/test_server.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using nlohmann::json;
using test::run_uavmarl;
using test::ScratchDir;

config::Schema replay_schema() {
  config::Schema schema = cli::run_schema(test::serve_registry());
  declare_serve_keys(schema);
  return schema;
}

using test::recorded_file;

std::vector<Cell> recorded_cells(const std::string& path, int episode, int step) {
  auto file = h5::File::open_read_only(path);
  const std::string group = "eval/trajectories/" + std::to_string(episode);
  const auto positions = h5::read_array<int16_t>(file, group + "/positions");
  const size_t fleet = positions.dims[1];
  std::vector<Cell> cells;
  for (size_t i = 0; i < fleet; ++i) {
    cells.push_back(
        {positions.data[(step * fleet + i) * 2], positions.data[(step * fleet + i) * 2 + 1]});
  }
  return cells;
}

std::vector<Cell> session_cells(const ReplaySession& session) {
  std::vector<Cell> cells;
  for (const Uav& u : session.env().uavs()) cells.push_back(u.cell);
  return cells;
}

ServeSettings paused() {
  ServeSettings s = test::quiet_settings();
  s.start_paused = true;
  return s;
}

TEST(ReplaySession, LandsOnTheRecordedPositionsWhereverItSeeks) {
  ReplaySession session(recorded_file(), replay_schema(), paused());
  ASSERT_EQ(session.episodes().size(), 2u);
  const int steps = session.episodes()[0].steps;
  ASSERT_GT(steps, 20);
  for (int t : {0, 1, 13, steps - 1}) {
    ASSERT_EQ(session.control({{"action", "seek"}, {"step", t}}).status, 200);
    EXPECT_EQ(session.position(), t);
    EXPECT_EQ(session_cells(session), recorded_cells(recorded_file(), 0, t)) << "step " << t;
  }
  ASSERT_EQ(session.control({{"action", "episode"}, {"episode", 1}}).status, 200);
  EXPECT_EQ(session.position(), 0);
  ASSERT_EQ(session.control({{"action", "step"}, {"steps", 4}}).status, 200);
  EXPECT_EQ(session_cells(session), recorded_cells(recorded_file(), 1, 4));
  const json state = session.state();
  EXPECT_EQ(state["mode"], "replay");
  EXPECT_EQ(state["replay"]["episode"], 1);
  EXPECT_EQ(state["replay"]["position"], 4);
  EXPECT_EQ(state["step"], 4);
}

TEST(ReplaySession, PlaysAtItsPaceAndStopsAtTheEnd) {
  ServeSettings settings = paused();
  settings.start_paused = false;
  ReplaySession session(recorded_file(), replay_schema(), settings);
  const int steps = session.episodes()[0].steps;
  for (int i = 0; i < steps + 5; ++i) session.tick();
  EXPECT_EQ(session.position(), steps);
  EXPECT_FALSE(session.running());
  EXPECT_TRUE(session.env().done());
  ASSERT_EQ(session.control({{"action", "play"}}).status, 200);  // again, from the start
  EXPECT_EQ(session.position(), 0);
  EXPECT_TRUE(session.running());
}

TEST(ReplaySession, RefusalsChangeNothing) {
  ReplaySession session(recorded_file(), replay_schema(), paused());
  ASSERT_EQ(session.control({{"action", "seek"}, {"step", 3}}).status, 200);
  const std::string before = session.state().dump();
  const int steps = session.episodes()[0].steps;
  EXPECT_EQ(session.control({{"action", "seek"}, {"step", steps + 1}}).status, 400);
  EXPECT_EQ(session.control({{"action", "seek"}}).status, 400);
  EXPECT_EQ(session.control({{"action", "episode"}, {"episode", 7}}).status, 400);
  EXPECT_EQ(session.control({{"action", "speed"}, {"steps_per_second", 0}}).status, 400);
  EXPECT_EQ(session.control({{"action", "reset"}, {"seed", 1}}).status, 400);
  EXPECT_EQ(session.request({{"clinic", "CHU Brugmann"}, {"urgency", "urgent"}}).status, 409);
  EXPECT_EQ(session.state().dump(), before);
}

TEST(ReplaySession, ServesItsIndexAndTimelineOverHttp) {
  test::TestServer server(
      std::make_unique<ReplaySession>(recorded_file(), replay_schema(), paused()), paused());
  HttpClient client("127.0.0.1", server.port());
  const json index = json::parse(client.get("/api/replay").body);
  EXPECT_EQ(index["policy"], "greedy");
  ASSERT_EQ(index["episodes"].size(), 2u);
  EXPECT_EQ(index["episodes"][1]["episode"], 1);
  ASSERT_EQ(client.post("/api/control", R"({"action": "seek", "step": 10})").status, 200);
  EXPECT_EQ(json::parse(client.get("/api/state").body)["step"], 10);
  EXPECT_EQ(
      client.post("/api/requests", R"({"clinic": "CHU Brugmann", "urgency": "urgent"})").status,
      409);
  ASSERT_EQ(client.post("/api/control", R"({"action": "speed", "steps_per_second": 200})").status,
            200);
  ASSERT_EQ(client.post("/api/control", R"({"action": "play"})").status, 200);
  int step = 10;
  for (int i = 0; i < 500 && step <= 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    step = json::parse(client.get("/api/state").body)["step"];
  }
  EXPECT_GT(step, 20);
}

TEST(ReplayCommand, RefusesAFileWithoutRecordings) {
  ScratchDir dir;
  ASSERT_EQ(
      run_uavmarl("eval --policy greedy --episodes 2 --fleet 4 --out plain.h5 --quiet", dir.path())
          .exit_code,
      0);
  const auto r = run_uavmarl("serve --replay plain.h5 --port 0 2>&1", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plain.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--record K"), std::string::npos) << r.output;
  const auto missing = run_uavmarl("serve --replay nothing.h5 --port 0 2>&1", dir.path());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("'nothing.h5' is not a file"), std::string::npos) << missing.output;
}

TEST(ReplayCommand, RefusesRecordingsThatDoNotMatchTheReSimulation) {
  ScratchDir dir;
  const std::string copy = dir.file("moved.h5");
  std::filesystem::copy_file(recorded_file(), copy);
  // Move UAV 0 by one cell at step 3 of episode 1, as a damaged or foreign file would.
  const auto py = test::run_shell("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + copy +
                                  "', 'r+'); d = f['eval/trajectories/1/positions']; p = d[...]; "
                                  "p[3, 0, 0] += 1; d[...] = p\" 2>&1");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  const auto r = run_uavmarl("serve --replay moved.h5 --port 0 2>&1", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("moved.h5': episode 1 differs from its re-simulation at step 3: UAV 0"),
            std::string::npos)
      << r.output;
}

// A damaged file, each way the reader must refuse rather than read out of bounds or fail
// inside: positions of another fleet, an episode group that is not a number, an action
// the simulator has no meaning for. Each exits 2 naming the file.
TEST(ReplayCommand, RefusesDamagedRecordingsWithExitTwo) {
  const struct {
    const char* name;
    const char* python;  // run on the copy's h5py File f
    const char* expected;
  } cases[] = {
      {"shape",
       "p = f['eval/trajectories/1/positions'][:, :1, :]; "
       "del f['eval/trajectories/1/positions']; f['eval/trajectories/1/positions'] = p",
       "is not shaped for"},
      {"name", "f.move('eval/trajectories/1', 'eval/trajectories/one')", "is not a number"},
      {"action", "d = f['eval/trajectories/1/actions']; a = d[...]; a[2, 0] = 9; d[...] = a",
       "cannot be replayed"},
  };
  for (const auto& c : cases) {
    ScratchDir dir;
    const std::string copy = dir.file("damaged.h5");
    std::filesystem::copy_file(recorded_file(), copy);
    const auto py = test::run_shell("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + copy +
                                    "', 'r+'); " + c.python + "\" 2>&1");
    ASSERT_EQ(py.exit_code, 0) << c.name << ": " << py.output;
    const auto r = run_uavmarl("serve --replay damaged.h5 --port 0 2>&1", dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("damaged.h5"), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
  }
}

}  // namespace
}  // namespace uavmarl
