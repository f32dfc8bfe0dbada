// `uavmarl sweep` as batch jobs use it: one file per cell, sweep.h5 rebuilt from them,
// done cells skipped and never touched, shards that split the cells, results that do not
// depend on threads or interruptions (SIGKILL at several moments, SIGINT mid-training),
// and bad input refused with exit 2 before anything is written.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "core/run/train_job.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/background_run.h"
#include "tests/support/programs.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kTinyWorld = " " + test::kTinyWorld;
// 8 heuristic cells of the tiny world, a few milliseconds each.
const std::string kHeuristic =
    "sweep" + kTinyWorld + " --algo greedy,random --fleet 2,3 --seeds 0-1 --episodes 3 --quiet";
// 12 heuristic cells of the built-in city, slow enough to be killed between two of them.
const std::string kSlowHeuristic =
    "sweep --algo greedy,random --fleet 4,8 --seeds 0-2 --episodes 20 --threads 1 --quiet";
// PPO as in train_command_test: 40 iterations, a checkpoint every 2; then greedy cells.
const std::string kLearning =
    "sweep" + kTinyWorld +
    " --algo ppo,greedy --fleet 2 --seeds 0-1 --ppo.hidden 32,32 --ppo.num_epochs 2 "
    "--ppo.train_batch_size 500 --train.workers 2 --train.envs_per_worker 2 "
    "--train.env_steps 20000 --train.checkpoint_every 2 --episodes 10 --quiet";

std::string folder(const test::ScratchDir& dir, const std::string& experiment = "default") {
  return dir.path() + "/results/" + experiment;
}

// The finished cell files of FOLDER (not sweep.h5, not partial files or checkpoints).
std::vector<std::string> cell_files(const std::string& path) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(path, error)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".h5") && name != "sweep.h5") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

struct FileStamp {
  ino_t inode = 0;
  int64_t mtime_ns = 0;
  bool operator==(const FileStamp&) const = default;
};

std::map<std::string, FileStamp> stamps(const std::string& path) {
  std::map<std::string, FileStamp> result;
  for (const std::string& name : cell_files(path)) {
    struct stat info {};
    EXPECT_EQ(::stat((path + "/" + name).c_str(), &info), 0);
    result[name] = {info.st_ino, int64_t(info.st_mtim.tv_sec) * 1000000000 + info.st_mtim.tv_nsec};
  }
  return result;
}

void expect_untouched(const std::map<std::string, FileStamp>& before, const std::string& path) {
  const auto after = stamps(path);
  for (const auto& [name, stamp] : before) {
    ASSERT_TRUE(after.count(name)) << name << " was lost";
    EXPECT_EQ(after.at(name), stamp) << name << " was rewritten";
  }
}

// Two columns equal bit for bit (NaN included: an undefined rate).
bool same_bits(const h5::ColumnData& x, const h5::ColumnData& y) {
  if (x.index() != y.index()) return false;
  if (const auto* a = std::get_if<std::vector<double>>(&x)) {
    const auto& b = std::get<std::vector<double>>(y);
    return a->size() == b.size() && std::memcmp(a->data(), b.data(), a->size() * 8) == 0;
  }
  return x == y;
}

// Every column of TABLE in both files, but the wall-clock ones.
void expect_same_table(const h5::File& a, const h5::File& b, const char* table) {
  const h5::Table x = h5::read_table(a, table);
  const h5::Table y = h5::read_table(b, table);
  ASSERT_EQ(x.schema(), y.schema()) << a.path() << " " << table;
  for (size_t c = 0; c < x.num_columns(); ++c) {
    const std::string& name = x.column_name(c);
    if (name == "wall_s" || name == "samples_per_s") continue;
    EXPECT_TRUE(same_bits(x.column_data(c), y.column_data(c))) << a.path() << " " << name;
  }
}

// The evaluation episodes and, for a learning cell, the curve.
void expect_same_cell(const std::string& a_path, const std::string& b_path) {
  const auto a = h5::File::open_read_only(a_path);
  const auto b = h5::File::open_read_only(b_path);
  expect_same_table(a, b, "eval/episodes");
  ASSERT_EQ(h5::exists(a, "train/curve"), h5::exists(b, "train/curve"));
  if (h5::exists(a, "train/curve")) expect_same_table(a, b, "train/curve");
}

void expect_same_sweep(const std::string& a, const std::string& b) {
  const auto names = cell_files(a);
  ASSERT_EQ(names, cell_files(b));
  for (const std::string& name : names) expect_same_cell(a + "/" + name, b + "/" + name);
}

std::vector<std::string> summary_column(const std::string& path, const char* field) {
  auto file = h5::File::open_read_only(path + "/sweep.h5");
  return h5::read_column<std::string>(file, "cells", field);
}

TEST(SweepCommand, WritesOneFilePerCellAndASummaryThenSkipsThem) {
  test::ScratchDir dir;
  const auto r = test::run_uavmarl(kHeuristic + " --threads 2", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cells: 8 run, 0 skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("overhead"), std::string::npos) << r.output;
  const std::string out = folder(dir);
  const std::vector<std::string> expected = {"greedy-n2-l0.2-s0.h5", "greedy-n2-l0.2-s1.h5",
                                             "greedy-n3-l0.2-s0.h5", "greedy-n3-l0.2-s1.h5",
                                             "random-n2-l0.2-s0.h5", "random-n2-l0.2-s1.h5",
                                             "random-n3-l0.2-s0.h5", "random-n3-l0.2-s1.h5"};
  EXPECT_EQ(cell_files(out), expected);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_FALSE(entry.path().string().ends_with(".partial")) << entry.path();
  }
  {
    auto cell = h5::File::open_read_only(out + "/random-n3-l0.2-s1.h5");
    const std::string config = h5::read_string_attr(cell, "config");
    EXPECT_NE(config.find("[fleet]\n# Fleet size N [UAVs]; integer >= 1\nsize = 3\n"),
              std::string::npos);
    EXPECT_NE(config.find("policy = random"), std::string::npos);
    EXPECT_EQ(h5::read_string_attr(cell, "algorithm"), "random");
    EXPECT_EQ(h5::table_rows(cell, "eval/episodes"), 3u);
  }
  EXPECT_EQ(summary_column(out, "status"), std::vector<std::string>(8, "done"));
  EXPECT_EQ(summary_column(out, "key")[7], "algo=random fleet=3 arrival_rate=0.2 seed=1");
  auto summary = h5::File::open_read_only(out + "/sweep.h5");
  EXPECT_NE(h5::read_string_attr(summary, "config").find("seeds = 0,1"), std::string::npos);

  const auto before = stamps(out);
  const auto again = test::run_uavmarl(kHeuristic + " --threads 3", dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("cells: 0 run, 8 skipped"), std::string::npos) << again.output;
  expect_untouched(before, out);

  // --overwrite redoes every cell.
  const auto redo = test::run_uavmarl(kHeuristic + " --overwrite", dir.path());
  ASSERT_EQ(redo.exit_code, 0) << redo.output;
  EXPECT_NE(redo.output.find("cells: 8 run, 0 skipped"), std::string::npos) << redo.output;
  EXPECT_NE(stamps(out).at("greedy-n2-l0.2-s0.h5"), before.at("greedy-n2-l0.2-s0.h5"));
}

TEST(SweepCommand, ListPrintsTheCellsAndRunsNothing) {
  test::ScratchDir dir;
  const auto list = test::run_uavmarl(kHeuristic + " --list", dir.path());
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("8 cells"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("    7  todo"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("random-n3-l0.2-s1.h5  "), std::string::npos) << list.output;
  EXPECT_FALSE(fs::exists(dir.path() + "/results"));

  ASSERT_EQ(test::run_uavmarl(kHeuristic + " --shard 1/2", dir.path()).exit_code, 0);
  const auto after = test::run_uavmarl(kHeuristic + " --list", dir.path());
  EXPECT_NE(after.output.find("    0  todo"), std::string::npos) << after.output;
  EXPECT_NE(after.output.find("    1  done"), std::string::npos) << after.output;
  const auto shard = test::run_uavmarl(kHeuristic + " --list --shard 0/2", dir.path());
  EXPECT_NE(shard.output.find("4 in shard 0/2"), std::string::npos) << shard.output;
  EXPECT_EQ(shard.output.find("    1  "), std::string::npos) << shard.output;
}

TEST(SweepCommand, ShardsAndThreadCountsGiveTheResultsOfOneWholeSweep) {
  test::ScratchDir dir;
  ASSERT_EQ(
      test::run_uavmarl(kHeuristic + " --threads 1 --run.experiment whole", dir.path()).exit_code,
      0);
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    const auto r = test::run_uavmarl(
        kHeuristic + " --threads 3 --run.experiment split --shard " + shard, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string split = folder(dir, "split");
    auto summary = h5::File::open_read_only(split + "/sweep.h5");
    EXPECT_EQ(h5::table_rows(summary, "cells"), 8u);  // every cell, whatever the shard
  }
  EXPECT_EQ(summary_column(folder(dir, "split"), "status"), std::vector<std::string>(8, "done"));
  expect_same_sweep(folder(dir, "whole"), folder(dir, "split"));
}

TEST(SweepCommand, BadInputExitsTwoAndWritesNothing) {
  test::ScratchDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"--axis flet.size=2,3", "did you mean fleet.size"},
      {"--axis fleet.size=", "empty"},
      {"--fleet ''", "empty"},
      {"--fleet 2,0", "fleet.size: '0'"},
      {"--arrival-rate 0.1,x", "tasks.arrival_rate"},
      {"--seeds 3-1", "empty"},
      {"--algo greedy,nope", "'nope' is neither a registered algorithm"},
      {"--axis run.threads=1,2", "cannot be swept"},
      {"--shard 3/2", "--shard '3/2'"},
      {"--shard 0/0", "--shard '0/0'"},
      {"--shard -1/2", "--shard '-1/2'"},
      {"--shard a/b", "--shard 'a/b'"},
  };
  for (const auto& [option, message] : cases) {
    // "--fleet 2,0" replaces kHeuristic's --fleet: an option may be given once.
    const auto space = option.find(' ');
    const auto r = test::run_uavmarl(
        test::with_option(kHeuristic, option.substr(2, space - 2), option.substr(space + 1)),
        dir.path());
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << option << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir.path() + "/results")) << option;
  }
}

TEST(SweepCommand, RefusesAFolderOfAnotherSweepConfiguration) {
  test::ScratchDir dir;
  ASSERT_EQ(test::run_uavmarl(kHeuristic, dir.path()).exit_code, 0);
  const std::string out = folder(dir);
  const auto before = stamps(out);

  // A changed axis list: the manifest in sweep.h5 says so.
  const auto axes = test::run_uavmarl(test::with_option(kHeuristic, "fleet", "2,3,4"), dir.path());
  EXPECT_EQ(axes.exit_code, 2) << axes.output;
  EXPECT_NE(axes.output.find("sweep.h5' was written by a different sweep configuration"),
            std::string::npos)
      << axes.output;
  EXPECT_NE(axes.output.find("sweep.fleet is '2,3' there and '2,3,4' here"), std::string::npos)
      << axes.output;
  // A changed key, with the manifest gone: the cell files say so.
  fs::remove(out + "/sweep.h5");
  const auto key = test::run_uavmarl(test::with_option(kHeuristic, "episodes", "4"), dir.path());
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_NE(key.output.find("greedy-n2-l0.2-s0.h5' was written by a different sweep"),
            std::string::npos)
      << key.output;
  EXPECT_NE(key.output.find("eval.episodes is '3' there and '4' here"), std::string::npos)
      << key.output;
  EXPECT_FALSE(fs::exists(out + "/sweep.h5"));
  expect_untouched(before, out);

  // --summarise rebuilds the summary from the files, running nothing.
  const auto summarise = test::run_uavmarl(kHeuristic + " --summarise", dir.path());
  ASSERT_EQ(summarise.exit_code, 0) << summarise.output;
  EXPECT_EQ(summary_column(out, "status"), std::vector<std::string>(8, "done"));
  expect_untouched(before, out);
}

TEST(SweepCommand, AnExperimentFileDescribesAWholeSweep) {
  test::ScratchDir dir;
  dir.write("sweep.ini",
            "[sweep]\nalgo = greedy,random\nfleet = 2,3\nseeds = 0-1\n"
            "axis = mission.max_steps=60,80\n[eval]\nepisodes = 2\n[run]\nexperiment = ini\n");
  const std::string command = "sweep" + kTinyWorld + " --config sweep.ini --quiet";
  const auto list = test::run_uavmarl(command + " --list", dir.path());
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("16 cells"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("greedy-n2-l0.2-s1_mission.max_steps-80.h5"), std::string::npos)
      << list.output;
  // The command line wins over the file, list by list.
  const auto narrowed = test::run_uavmarl(command + " --algo greedy --list", dir.path());
  EXPECT_NE(narrowed.output.find("8 cells"), std::string::npos) << narrowed.output;
  const auto run = test::run_uavmarl(command + " --axis mission.max_steps=70", dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(cell_files(folder(dir, "ini")).size(), 8u);
  auto cell =
      h5::File::open_read_only(folder(dir, "ini") + "/random-n3-l0.2-s1_mission.max_steps-70.h5");
  EXPECT_NE(h5::read_string_attr(cell, "config").find("max_steps = 70"), std::string::npos);
  auto summary = h5::File::open_read_only(folder(dir, "ini") + "/sweep.h5");
  EXPECT_EQ(h5::read_column<std::string>(summary, "cells", "mission_max_steps")[0], "70");
  // train and eval read the same file: its [sweep] section is part of every schema.
  EXPECT_EQ(
      test::run_uavmarl("eval" + kTinyWorld + " --config sweep.ini --out e.h5 --quiet", dir.path())
          .exit_code,
      0);
}

TEST(SweepCommand, SummaryIsACleanDataFrame) {
  UAVMARL_REQUIRE_TOOLS({"python3"}, {"h5py", "pandas"});
  test::ScratchDir dir;
  ASSERT_EQ(test::run_uavmarl(kHeuristic + " --axis mission.max_steps=90", dir.path()).exit_code,
            0);
  const std::string script =
      "import h5py, pandas\n"
      "df = pandas.DataFrame(h5py.File('results/default/sweep.h5', 'r')['cells'][:])\n"
      "print(df.shape[0], df['status'].str.decode('utf-8').eq('done').all(), "
      "sorted(set(df['fleet_size'])), round(df['success_rate'].between(0, 1).mean(), 1), "
      "df['train_wall_s'].isna().all(), df['mission_max_steps'][0].decode())\n"
      "print(','.join(df.columns))\n";
  dir.write("read.py", script);
  const std::string command =
      "cd '" + dir.path() + "' && /usr/bin/python3 read.py > frame.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(dir.file("frame.txt"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "8 True [2, 3] 1.0 True 90\n"
            "index,key,status,file,algorithm,kind,fleet_size,arrival_rate,seed,mission_max_steps,"
            "eval_episodes,success_rate,mission_time_s,episode_return,delivered,delivered_on_time,"
            "on_time_rate,deaths,energy_wh,distance_km,eval_wall_s,train_iterations,"
            "train_env_steps,train_agent_steps,train_wall_s,train_final_success_rate,"
            "train_final_episode_return\n");
}

TEST(SweepCommand, SigkillAtAnyMomentThenTheSameCommandFinishesEveryCell) {
  test::ScratchDir dir;
  const auto whole = test::run_uavmarl(kSlowHeuristic + " --run.experiment whole", dir.path());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string cut = folder(dir, "cut");
  const std::string command = kSlowHeuristic + " --run.experiment cut";
  std::map<std::string, FileStamp> finished;
  for (const size_t files : {1u, 3u}) {
    test::BackgroundRun run(command, dir.path());
    ASSERT_TRUE(run.wait_until([&] { return cell_files(cut).size() >= files; }, 60s))
        << "the sweep ended before its cell file " << files;
    EXPECT_EQ(run.signal_and_wait(SIGKILL), 128 + SIGKILL);
    ASSERT_LT(cell_files(cut).size(), 12u) << "the kill came too late to test anything";
    expect_untouched(finished, cut);
    finished = stamps(cut);
  }
  const auto rest = test::run_uavmarl(command, dir.path());
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  EXPECT_NE(rest.output.find(std::to_string(finished.size()) + " skipped"), std::string::npos)
      << rest.output;
  expect_untouched(finished, cut);
  EXPECT_EQ(summary_column(cut, "status"), std::vector<std::string>(12, "done"));
  expect_same_sweep(folder(dir, "whole"), cut);
}

// Whether `uavmarl train` runs on the tiny world at all, asked once: a trainer that fails
// shows as this one clear message instead of a cascade of resume mismatches.
bool training_works() {
  static const bool works = [] {
    test::ScratchDir dir;
    return test::run_uavmarl(
               "train" + kTinyWorld +
                   " --ppo.hidden 8 --train.workers 1 --train.envs_per_worker 1 "
                   "--ppo.train_batch_size 100 --ppo.minibatch_size 50 --train.env_steps 100 "
                   "--episodes 1 --quiet --out t.h5",
               dir.path())
               .exit_code == 0;
  }();
  return works;
}

class SweepLearningInterrupt : public ::testing::TestWithParam<int> {};

TEST_P(SweepLearningInterrupt, MidTrainingThenTheSameCommandResumesBitForBit) {
  // Training is part of every build: a build that cannot train fails here, not skips.
  ASSERT_TRUE(training_works()) << "uavmarl train failed on the tiny world";
  const int signal = GetParam();
  test::ScratchDir dir;
  const auto whole =
      test::run_uavmarl(kLearning + " --threads 2 --run.experiment whole", dir.path());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_NE(whole.output.find("cells: 4 run"), std::string::npos) << whole.output;

  const std::string cut = folder(dir, "cut");
  const std::string command = kLearning + " --threads 1 --run.experiment cut";
  {
    test::BackgroundRun run(command, dir.path());
    ASSERT_TRUE(
        run.wait_until([&] { return checkpoint_iteration(cut + "/ppo-n2-l0.2-s0.h5") >= 4; }, 60s));
    EXPECT_EQ(run.signal_and_wait(signal), signal == SIGKILL ? 128 + SIGKILL : 130);
  }
  ASSERT_FALSE(fs::exists(cut + "/ppo-n2-l0.2-s0.h5")) << "the signal came too late";
  const int64_t at = checkpoint_iteration(cut + "/ppo-n2-l0.2-s0.h5");
  ASSERT_GE(at, 4);
  const auto list = test::run_uavmarl(command + " --list", dir.path());
  EXPECT_NE(list.output.find("resumable at iteration " + std::to_string(at)), std::string::npos)
      << list.output;
  if (signal != SIGKILL) {
    EXPECT_EQ(summary_column(cut, "status")[0], "resumable");
  }

  const auto rest = test::run_uavmarl(command, dir.path());
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  // The log says which cell continued and from where (a batch job's only record of it).
  EXPECT_NE(rest.output.find("resumed from its checkpoint at iteration " + std::to_string(at)),
            std::string::npos)
      << rest.output;
  EXPECT_FALSE(fs::exists(cut + "/ppo-n2-l0.2-s0.h5.ckpt"));
  EXPECT_EQ(summary_column(cut, "status"), std::vector<std::string>(4, "done"));
  expect_same_sweep(folder(dir, "whole"), cut);
}

INSTANTIATE_TEST_SUITE_P(Signals, SweepLearningInterrupt, ::testing::Values(SIGINT, SIGKILL),
                         [](const auto& info) {
                           return std::string(info.param == SIGINT ? "Sigint" : "Sigkill");
                         });

}  // namespace
}  // namespace uavmarl
