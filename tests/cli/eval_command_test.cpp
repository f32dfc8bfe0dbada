// `uavmarl eval` end to end: the file it writes (read back through the HDF5 API), the
// table it prints, and every kind of bad input, each with exit code 2 and no file left.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config/config.h"
#include "core/config/ini.h"
#include "core/env/env.h"
#include "core/env/env_keys.h"
#include "core/env/reward_rows.h"
#include "core/env/scenario.h"
#include "core/eval/trajectory.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::run_uavmarl;
using test::ScratchDir;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool any_partial_file(const std::string& directory) {
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.path().string().ends_with(".partial")) return true;
  }
  return false;
}

TEST(EvalCommand, WritesTheResultLayoutAndPrintsTheTable) {
  ScratchDir dir;
  const auto r = run_uavmarl(
      "eval --policy greedy --episodes 40 --fleet 4 --seed 3 --record 2 "
      "--out run.h5 --quiet",
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("success rate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("on-time rate, critical"), std::string::npos);
  EXPECT_NE(r.output.find("deaths per episode"), std::string::npos);
  EXPECT_NE(r.output.find("results: run.h5"), std::string::npos);
  EXPECT_FALSE(any_partial_file(dir.path()));

  auto file = h5::File::open_read_only(dir.file("run.h5"));
  for (const char* attr : {"uavmarl_version", "git_commit", "created_utc", "command_line", "config",
                           "algorithm", "seed", "hostname"}) {
    EXPECT_TRUE(h5::has_attr(file, attr)) << attr;
  }
  EXPECT_EQ(h5::read_string_attr(file, "algorithm"), "greedy");
  EXPECT_EQ(h5::read_string_attr(file, "seed"), "3");
  const std::string config = h5::read_string_attr(file, "config");
  EXPECT_NE(config.find("[fleet]"), std::string::npos) << config;
  EXPECT_NE(config.find("size = 4"), std::string::npos) << config;

  EXPECT_EQ(h5::table_rows(file, "scenario/depots"), 2u);
  EXPECT_EQ(h5::table_rows(file, "scenario/clinics"), 6u);
  const auto names = h5::read_column<std::string>(file, "scenario/depots", "name");
  EXPECT_EQ(names[0], "UZ Brussel");

  EXPECT_EQ(h5::table_rows(file, "eval/episodes"), 40u);
  const auto fields = h5::table_fields(file, "eval/episodes");
  for (const char* field :
       {"episode", "seed", "success", "mission_time_s", "deaths", "on_time_rate_critical",
        "episode_return", "return_per_uav", "distance_km", "energy_wh", "conflicts",
        "comm_contacts", "on_time_feasible", "tasks_created", "expired", "active_at_end"}) {
    EXPECT_NE(std::find(fields.begin(), fields.end(), field), fields.end()) << field;
  }
  // Counters balance in what was written, too.
  const auto created = h5::read_column<int64_t>(file, "eval/episodes", "tasks_created");
  const auto delivered = h5::read_column<int64_t>(file, "eval/episodes", "delivered");
  const auto expired = h5::read_column<int64_t>(file, "eval/episodes", "expired");
  const auto active = h5::read_column<int64_t>(file, "eval/episodes", "active_at_end");
  for (size_t e = 0; e < created.size(); ++e) {
    EXPECT_EQ(created[e], delivered[e] + expired[e] + active[e]) << "episode " << e;
  }

  const auto summary = h5::open_group(file, "eval/summary");
  EXPECT_EQ(h5::read_int_attr(summary, "episodes"), 40);
  EXPECT_EQ(h5::read_string_attr(summary, "policy"), "greedy");
  const double mean = h5::read_double_attr(summary, "mission_time_s_mean");
  EXPECT_LE(h5::read_double_attr(summary, "mission_time_s_ci95_low"), mean);
  EXPECT_GE(h5::read_double_attr(summary, "mission_time_s_ci95_high"), mean);

  EXPECT_EQ(h5::list_members(h5::open_group(file, "eval/trajectories")),
            (std::vector<std::string>{"0", "1"}));
  const auto steps = h5::read_column<int64_t>(file, "eval/episodes", "steps");
  const auto positions =
      h5::read_array<int16_t>(h5::open_group(file, "eval/trajectories/0"), "positions");
  EXPECT_EQ(positions.dims, (std::vector<hsize_t>{static_cast<hsize_t>(steps[0]), 4, 2}));
  const auto actions =
      h5::read_array<int8_t>(h5::open_group(file, "eval/trajectories/0"), "actions");
  EXPECT_EQ(actions.dims, (std::vector<hsize_t>{static_cast<hsize_t>(steps[0]), 4}));
  EXPECT_EQ(h5::table_rows(file, "eval/trajectories/0/tasks"), static_cast<hsize_t>(created[0]));
}

// The environment configuration a result file was made with: its `config` attribute,
// read back through the environment's keys.
EnvConfig stored_env_config(const h5::File& file) {
  config::Schema schema;
  declare_env_keys(schema);
  config::Config config(schema);
  const std::string ini = h5::read_string_attr(file, "config");
  for (const config::IniEntry& entry : config::parse_ini(ini, "config")) {
    if (schema.contains(entry.key)) config.set(entry.key, entry.value, "config");
  }
  return env_config_from(config);
}

template <class T>
std::vector<T> row(const h5::Array<T>& array, size_t t) {
  const size_t width = array.data.size() / array.dims[0];
  return {array.data.begin() + t * width, array.data.begin() + (t + 1) * width};
}

// A recording is a complete account of its episode: a fresh Env reset with the episode's
// seed (the seed column of /eval/episodes) and stepped with the recorded actions sees, at
// every step, the recorded observations, battery, inventories and rewards, and ends in the
// recorded final state. Greedy delivers (a terminated episode); random play with a short
// time-out is truncated. The observation is widened by obs.pending_tasks and
// obs.mission_progress, which its layout attribute must follow.
struct RecordCase {
  const char* name;
  std::string arguments;
  bool terminates = false;  // episode 0 ends terminated (else truncated)
};

class EvalRecording : public ::testing::TestWithParam<RecordCase> {};

TEST_P(EvalRecording, ReplaysFromTheEpisodeSeedToTheRecordedFinalState) {
  ScratchDir dir;
  const auto r = run_uavmarl(GetParam().arguments + " --episodes 4 --record 3 --out run.h5 --quiet",
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto file = h5::File::open_read_only(dir.file("run.h5"));
  const EnvConfig env_config = stored_env_config(file);
  const auto scenario = Scenario::load(env_config);
  const auto fleet = static_cast<hsize_t>(env_config.fleet_size);
  const auto clinics = static_cast<hsize_t>(scenario->clinics().size());
  const auto obs_size = static_cast<hsize_t>(Env::observation_size(env_config));
  constexpr auto kRows = static_cast<hsize_t>(kRewardRowCount);
  const auto seeds = h5::read_column<std::string>(file, "eval/episodes", "seed");
  const auto steps = h5::read_column<int64_t>(file, "eval/episodes", "steps");
  const auto success = h5::read_column<bool>(file, "eval/episodes", "success");
  const auto terminated = h5::read_column<bool>(file, "eval/episodes", "terminated");
  const auto truncated = h5::read_column<bool>(file, "eval/episodes", "truncated");
  ASSERT_EQ(h5::list_members(h5::open_group(file, "eval/trajectories")),
            (std::vector<std::string>{"0", "1", "2"}));

  for (size_t e = 0; e < 3; ++e) {
    SCOPED_TRACE("episode " + std::to_string(e));
    const auto group = h5::open_group(file, "eval/trajectories/" + std::to_string(e));
    const auto T = static_cast<hsize_t>(steps[e]);
    const auto positions = h5::read_array<int16_t>(group, "positions");
    const auto actions = h5::read_array<int8_t>(group, "actions");
    const auto rewards = h5::read_array<float>(group, "rewards");
    const auto payload = h5::read_array<int8_t>(group, "payload");
    const auto battery = h5::read_array<float>(group, "battery_wh");
    const auto inventory = h5::read_array<float>(group, "inventory");
    const auto observations = h5::read_array<float>(group, "observations");
    const auto reward_rows = h5::read_array<float>(group, "reward_rows");
    EXPECT_EQ(positions.dims, (std::vector<hsize_t>{T, fleet, 2}));
    EXPECT_EQ(actions.dims, (std::vector<hsize_t>{T, fleet}));
    EXPECT_EQ(rewards.dims, (std::vector<hsize_t>{T, fleet}));
    EXPECT_EQ(payload.dims, (std::vector<hsize_t>{T, fleet}));
    EXPECT_EQ(battery.dims, (std::vector<hsize_t>{T, fleet}));
    EXPECT_EQ(inventory.dims, (std::vector<hsize_t>{T, clinics}));
    ASSERT_EQ(observations.dims, (std::vector<hsize_t>{T, fleet, obs_size}));
    ASSERT_EQ(reward_rows.dims, (std::vector<hsize_t>{T, fleet, kRows}));
    EXPECT_EQ(h5::read_string_attr(h5::open_dataset(group, "observations"), "layout"),
              observation_layout(env_config));
    std::string names;
    for (const auto name : kRewardRowNames) names += (names.empty() ? "" : ",") + std::string(name);
    EXPECT_EQ(h5::read_string_attr(h5::open_dataset(group, "reward_rows"), "rows"), names);

    // reward_rows sums to rewards (each row rounded to float32 on its own).
    for (size_t k = 0; k < rewards.data.size(); ++k) {
      double sum = 0.0;
      for (size_t row = 0; row < kRows; ++row) sum += reward_rows.data[k * kRows + row];
      ASSERT_NEAR(sum, rewards.data[k], 1e-4 * std::max(1.0, std::abs(double{rewards.data[k]})))
          << "step " << k / fleet << ", UAV " << k % fleet;
    }

    // The replay.
    Env env(env_config, scenario);
    env.reset(std::stoull(seeds[e]));
    std::vector<float> obs(fleet * obs_size);
    std::vector<float> step_rewards(fleet);
    StepResult end;
    for (size_t t = 0; t < T; ++t) {
      ASSERT_FALSE(env.done()) << "step " << t;
      env.write_observations(obs);
      ASSERT_EQ(obs, row(observations, t)) << "observations, step " << t;
      std::vector<int16_t> cells;
      std::vector<float> wh;
      std::vector<float> units;
      for (const Uav& uav : env.uavs()) {
        cells.insert(cells.end(),
                     {static_cast<int16_t>(uav.cell.x), static_cast<int16_t>(uav.cell.y)});
        wh.push_back(static_cast<float>(uav.battery_wh));
      }
      for (hsize_t h = 0; h < clinics; ++h) units.push_back(static_cast<float>(env.inventory(h)));
      ASSERT_EQ(cells, row(positions, t)) << "positions, step " << t;
      ASSERT_EQ(wh, row(battery, t)) << "battery_wh, step " << t;
      ASSERT_EQ(units, row(inventory, t)) << "inventory, step " << t;
      const auto chosen = row(actions, t);
      end = env.step(chosen, step_rewards);
      ASSERT_EQ(step_rewards, row(rewards, t)) << "rewards, step " << t;
      std::vector<float> rows_now;
      for (const double v : env.step_reward_rows()) rows_now.push_back(static_cast<float>(v));
      ASSERT_EQ(rows_now, row(reward_rows, t)) << "reward_rows, step " << t;
    }
    EXPECT_TRUE(env.done());
    if (e == 0) {
      EXPECT_EQ(end.terminated, GetParam().terminates);
    }

    // The final state is the replayed Env's after the last action.
    const auto final_state =
        h5::open_group(file, "eval/trajectories/" + std::to_string(e) + "/final_state");
    EXPECT_EQ(h5::read_int_attr(final_state, "step"), env.step_count());
    EXPECT_EQ(h5::read_int_attr(final_state, "step"), steps[e]);
    EXPECT_EQ(h5::read_int_attr(final_state, "terminated"), end.terminated ? 1 : 0);
    EXPECT_EQ(h5::read_int_attr(final_state, "truncated"), end.truncated ? 1 : 0);
    EXPECT_EQ(h5::read_int_attr(final_state, "success"), end.success ? 1 : 0);
    EXPECT_EQ(end.terminated, static_cast<bool>(terminated[e]));
    EXPECT_EQ(end.truncated, static_cast<bool>(truncated[e]));
    EXPECT_EQ(end.success, static_cast<bool>(success[e]));
    std::vector<int16_t> cells;
    std::vector<int8_t> units_held;
    std::vector<float> wh;
    std::vector<int32_t> task_ids;
    std::vector<uint8_t> grounded;
    for (const Uav& uav : env.uavs()) {
      cells.insert(cells.end(),
                   {static_cast<int16_t>(uav.cell.x), static_cast<int16_t>(uav.cell.y)});
      units_held.push_back(static_cast<int8_t>(uav.payload));
      wh.push_back(static_cast<float>(uav.battery_wh));
      task_ids.push_back(uav.task_id);
      grounded.push_back(uav.grounded ? 1 : 0);
    }
    const auto final_positions = h5::read_array<int16_t>(final_state, "positions");
    EXPECT_EQ(final_positions.dims, (std::vector<hsize_t>{fleet, 2}));
    EXPECT_EQ(final_positions.data, cells);
    EXPECT_EQ(h5::read_array<int8_t>(final_state, "payload").data, units_held);
    EXPECT_EQ(h5::read_array<float>(final_state, "battery_wh").data, wh);
    EXPECT_EQ(h5::read_array<int32_t>(final_state, "task_id").data, task_ids);
    EXPECT_EQ(h5::read_array<uint8_t>(final_state, "grounded").data, grounded);
    std::vector<float> units;
    for (hsize_t h = 0; h < clinics; ++h) units.push_back(static_cast<float>(env.inventory(h)));
    EXPECT_EQ(h5::read_array<float>(final_state, "inventory").data, units);

    const std::string tasks = "eval/trajectories/" + std::to_string(e) + "/final_state/tasks";
    const auto active = env.active_tasks();
    ASSERT_EQ(h5::table_rows(file, tasks), active.size());
    const auto id = h5::read_column<int32_t>(file, tasks, "id");
    const auto source = h5::read_column<int32_t>(file, tasks, "source");
    const auto target = h5::read_column<int32_t>(file, tasks, "target");
    const auto urgency = h5::read_column<int8_t>(file, tasks, "urgency");
    const auto created = h5::read_column<int32_t>(file, tasks, "created");
    const auto deadline = h5::read_column<int32_t>(file, tasks, "deadline");
    const auto holder = h5::read_column<int32_t>(file, tasks, "holder");
    const auto late = h5::read_column<bool>(file, tasks, "late");
    for (size_t k = 0; k < active.size(); ++k) {
      EXPECT_EQ(id[k], active[k].id);
      EXPECT_EQ(source[k], active[k].source_depot);
      EXPECT_EQ(target[k], active[k].target_clinic);
      EXPECT_EQ(urgency[k], static_cast<int8_t>(active[k].urgency));
      EXPECT_EQ(created[k], active[k].created_step);
      EXPECT_EQ(deadline[k], active[k].deadline_step);
      EXPECT_EQ(holder[k], active[k].holder);
      EXPECT_EQ(static_cast<bool>(late[k]), active[k].late);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EvalRecording,
    ::testing::Values(RecordCase{"GreedyDelivers", "eval --policy greedy --fleet 4 --seed 3", true},
                      RecordCase{"RandomTimesOutWithAWiderObservation",
                                 "eval --policy random --fleet 3 --seed 1 --mission.max_steps 60 "
                                 "--obs.pending_tasks 3 --obs.mission_progress",
                                 false}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(EvalCommand, ResultsDoNotDependOnThreadCount) {
  ScratchDir dir;
  ASSERT_EQ(
      run_uavmarl("eval --policy random --episodes 30 --threads 1 --out a.h5 --quiet", dir.path())
          .exit_code,
      0);
  ASSERT_EQ(
      run_uavmarl("eval --policy random --episodes 30 --threads 2 --out b.h5 --quiet", dir.path())
          .exit_code,
      0);
  auto a = h5::File::open_read_only(dir.file("a.h5"));
  auto b = h5::File::open_read_only(dir.file("b.h5"));
  for (const char* field : {"episode_return", "mission_time_s", "distance_km"}) {
    EXPECT_EQ(h5::read_column<double>(a, "eval/episodes", field),
              h5::read_column<double>(b, "eval/episodes", field))
        << field;
  }
}

TEST(EvalCommand, DefaultPathNamesPolicyFleetRateAndSeed) {
  ScratchDir dir;
  const auto r =
      run_uavmarl("eval --policy random --episodes 3 --fleet 5 --arrival-rate 0.3 --seed 7 --quiet",
                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("results/default/random-n5-l0.3-s7.h5"))) << r.output;
}

// Another world (a preset, a scenario file) gets another default name, so the guide's
// `eval`, `eval --preset paper-table` and `eval --scenario ...` run one after the other in
// one folder (they once all wrote results/default/greedy-n8-l0.2-s0.h5, the later refused).
TEST(EvalCommand, DefaultPathNamesThePresetsAndTheScenariosWorld) {
  ScratchDir dir;
  const auto plain = run_uavmarl("eval --episodes 2 --quiet", dir.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("results: results/default/greedy-n8-l0.2-s0.h5"), std::string::npos)
      << plain.output;
  const auto preset = run_uavmarl("eval --preset paper-table --episodes 2 --quiet", dir.path());
  ASSERT_EQ(preset.exit_code, 0) << preset.output;
  EXPECT_NE(preset.output.find("results: results/default/greedy-n8-l0.2-s0-w"), std::string::npos)
      << preset.output;
  const std::string scenario =
      std::string(UAVMARL_SOURCE_DIR) + "/experiments/scenarios/brussels_facilities.csv";
  const auto city =
      run_uavmarl("eval --scenario " + scenario + " --episodes 2 --quiet", dir.path());
  ASSERT_EQ(city.exit_code, 0) << city.output;
  EXPECT_NE(city.output.find("results: results/default/greedy-n8-l0.2-s0-brussels_facilities-w"),
            std::string::npos)
      << city.output;
}

TEST(EvalCommand, ExistingResultIsRefusedWithoutOverwriteAndKept) {
  ScratchDir dir;
  ASSERT_EQ(run_uavmarl("eval --episodes 5 --out r.h5 --quiet", dir.path()).exit_code, 0);
  const std::string before = read_bytes(dir.file("r.h5"));
  const auto refused = run_uavmarl("eval --episodes 6 --out r.h5 --quiet", dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("--overwrite"), std::string::npos) << refused.output;
  EXPECT_EQ(read_bytes(dir.file("r.h5")), before);
  ASSERT_EQ(run_uavmarl("eval --episodes 6 --out r.h5 --overwrite --quiet", dir.path()).exit_code,
            0);
  auto file = h5::File::open_read_only(dir.file("r.h5"));
  EXPECT_EQ(h5::table_rows(file, "eval/episodes"), 6u);
}

struct BadInput {
  const char* name;
  std::string arguments;
  std::string expected;  // part of the message
};

class EvalBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(EvalBadInput, ExitsTwoWithAMessageAndLeavesNoFile) {
  ScratchDir dir;
  dir.write("binary.csv", std::string("name,role\0\x01\x02", 12));
  dir.write("malformed.csv", "name,role,lat,lon\nUZ Brussel,depot,50.88\n");
  dir.write("outside.csv",
            "name,role,lat,lon\nFar Away,depot,51.5,4.35\nB,depot,50.81611,4.40000\n"
            "c1,clinic,50.83361,4.34583\nc2,clinic,50.88583,4.33306\nc3,clinic,50.85417,4.36056\n"
            "c4,clinic,50.845607,4.317075\nc5,clinic,50.8252055,4.3787444\nc6,clinic,50.8050334,4."
            "3686235\n");
  dir.write("same_cell.csv",
            "name,role,lat,lon\nFirst,depot,50.88722,4.30778\nTwin,depot,50.88723,4.30779\n"
            "c1,clinic,50.83361,4.34583\nc2,clinic,50.88583,4.33306\nc3,clinic,50.85417,4.36056\n"
            "c4,clinic,50.845607,4.317075\nc5,clinic,50.8252055,4.3787444\nc6,clinic,50.8050334,4."
            "3686235\n");
  dir.write("bad.ini", "[fleet]\nsize = 8\nthis line is wrong\n");
  dir.write("blocker", "a regular file");
  const auto r = run_uavmarl(GetParam().arguments + " --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
    EXPECT_FALSE(entry.path().string().ends_with(".h5")) << entry.path();
    EXPECT_FALSE(entry.path().string().ends_with(".partial")) << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EvalBadInput,
    ::testing::Values(
        BadInput{"UnknownPolicy", "eval --policy nope", "greedy, random"},
        BadInput{"FleetZero", "eval --fleet 0", "fleet.size"},
        BadInput{"FleetNegative", "eval --fleet -3", "fleet.size"},
        BadInput{"RateAboveOne", "eval --arrival-rate 1.5", "tasks.arrival_rate"},
        BadInput{"RateNegative", "eval --arrival-rate -0.1", "tasks.arrival_rate"},
        BadInput{"NegativeEpisodes", "eval --episodes -5", "eval.episodes"},
        BadInput{"NegativeRecord", "eval --record -1", "eval.record"},
        BadInput{"UnknownOption", "eval --fleet-size 8", "--fleet-size"},
        BadInput{"UnknownKey", "eval --fleet.sise 8", "fleet.size"},
        BadInput{"MissingScenario", "eval --scenario missing.csv", "missing.csv"},
        BadInput{"BinaryScenario", "eval --scenario binary.csv", "binary"},
        BadInput{"MalformedScenario", "eval --scenario malformed.csv", "malformed.csv:2"},
        BadInput{"FacilityOutsideGrid", "eval --scenario outside.csv", "Far Away"},
        BadInput{"TwoFacilitiesOneCell", "eval --scenario same_cell.csv", "Twin"},
        BadInput{"MalformedIni", "eval --config bad.ini", "bad.ini:3"},
        BadInput{"MissingIni", "eval --config none.ini", "none.ini"},
        BadInput{"UnwritableOutput", "eval --episodes 2 --out blocker/x.h5", "blocker"},
        BadInput{"UnknownCommand", "evaluate", "unknown command 'evaluate'"},
        BadInput{"EpisodesTwice", "eval --episodes 5 --episodes 6",
                 "option '--eval.episodes' is given twice"},
        BadInput{"SeedTwice", "eval --seed 1 --seed 2", "option '--run.seed' is given twice"},
        BadInput{"AliasAndFullName", "eval --fleet 4 --fleet.size 6",
                 "option '--fleet.size' is given twice (as '--fleet' and '--fleet.size')"},
        BadInput{"MissingPlugin", "eval --plugin nowhere.so", "nowhere.so"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(EvalCommand, InterruptLeavesNoFileAndExits130) {
  ScratchDir dir;
  // Far more episodes than a second allows; SIGINT stops it at the next episode.
  const std::string command = "cd '" + dir.path() + "' && timeout --preserve-status -s INT 1 '" +
                              std::string(UAVMARL_BINARY) +
                              "' eval --episodes 200000 --fleet 16 --out big.h5 --quiet 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(dir.file("big.h5")));
  EXPECT_FALSE(fs::exists(dir.file("big.h5.partial")));
}

}  // namespace
}  // namespace uavmarl
