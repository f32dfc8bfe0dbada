// `uavmarl sweep` runs its cells in one shared TBB arena (core/sweep/sweep_runner.h): a
// cell's results, curve, final evaluation and every array of its final checkpoint
// (parameters, optimizer, sampler), are the bits of the same cell run alone by `uavmarl
// train`, for each algorithm the arena shares threads with (IMPALA and APPO in lock-step,
// train.deterministic = true); and an asynchronous cell keeps to the budget of OS threads the
// sweep gives it.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

// Tiny networks and budgets for every algorithm (a few seconds each); the sweep's base
// configuration and each `train` alike.
const std::string kTinyCells =
    " " + test::kTinyWorld +
    " --fleet 2 --train.workers 2 --train.envs_per_worker 2 --train.env_steps 2000"
    " --episodes 8 --quiet"
    " --ppo.hidden 16,16 --ppo.num_epochs 2 --ppo.train_batch_size 400"
    " --mappo.hidden 16,16 --mappo.num_epochs 2 --mappo.train_batch_size 400"
    " --a2c.hidden 16,16"
    " --ppo_lstm.hidden 16 --ppo_lstm.cell_size 8 --ppo_lstm.num_epochs 2"
    " --ppo_lstm.train_batch_size 400"
    " --impala.hidden 16,16 --impala.train_batch_size 400"
    " --appo.hidden 16,16 --appo.train_batch_size 400";
// IMPALA and APPO in lock-step, as train.deterministic makes them at any thread count.
const std::string kTiny = kTinyCells + " --train.deterministic true";

const std::vector<std::string> kAlgorithms = {"ppo-lstm", "ppo", "a2c", "impala", "appo", "mappo"};

// Wall-clock columns (IterationStats: *_fraction, *_s; the loop's wall_s, samples_per_s)
// are the only ones a seeded run may not repeat.
bool wall_clock(const std::string& name) {
  return name == "wall_s" || name == "samples_per_s" || name.ends_with("_fraction");
}

void expect_same_table(const h5::File& a, const h5::File& b, const char* table) {
  const h5::Table x = h5::read_table(a, table);
  const h5::Table y = h5::read_table(b, table);
  ASSERT_EQ(x.schema(), y.schema()) << a.path() << " " << table;
  ASSERT_GT(x.num_rows(), 0u) << a.path() << " " << table;
  for (size_t c = 0; c < x.num_columns(); ++c) {
    const std::string& name = x.column_name(c);
    if (wall_clock(name)) continue;
    const h5::ColumnData& u = x.column_data(c);
    const h5::ColumnData& v = y.column_data(c);
    ASSERT_EQ(u.index(), v.index()) << name;
    if (const auto* p = std::get_if<std::vector<double>>(&u)) {
      const auto& q = std::get<std::vector<double>>(v);  // bits: NaN == NaN
      ASSERT_EQ(p->size(), q.size()) << name;
      EXPECT_EQ(std::memcmp(p->data(), q.data(), p->size() * sizeof(double)), 0)
          << a.path() << " " << table << "." << name;
    } else {
      EXPECT_TRUE(u == v) << a.path() << " " << table << "." << name;
    }
  }
}

// Every numeric dataset under PATH of FILE, by its path, as raw bytes (so NaN == NaN).
std::map<std::string, std::vector<char>> numeric_arrays(const h5::File& file,
                                                        const std::string& path) {
  std::map<std::string, std::vector<char>> arrays;
  std::vector<std::string> pending = {path};
  while (!pending.empty()) {
    const std::string group = pending.back();
    pending.pop_back();
    for (const std::string& name : h5::list_members(h5::open_group(file, group))) {
      const std::string member = group + "/" + name;
      const h5::Handle object(H5Oopen(file.id(), member.c_str(), H5P_DEFAULT), H5Oclose);
      if (H5Iget_type(object.get()) == H5I_GROUP) {
        pending.push_back(member);
        continue;
      }
      if (H5Iget_type(object.get()) != H5I_DATASET) continue;
      const h5::Handle type(H5Dget_type(object.get()), H5Tclose);
      const H5T_class_t kind = H5Tget_class(type.get());
      if (kind != H5T_INTEGER && kind != H5T_FLOAT) continue;
      const h5::Handle space(H5Dget_space(object.get()), H5Sclose);
      const hssize_t points = H5Sget_simple_extent_npoints(space.get());
      std::vector<char> bytes(static_cast<size_t>(points) * H5Tget_size(type.get()));
      EXPECT_GE(H5Dread(object.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), 0)
          << member;
      arrays[member] = std::move(bytes);
    }
  }
  return arrays;
}

// The curve, the final evaluation's episodes and the final checkpoint's arrays.
void expect_same_results(const std::string& a_path, const std::string& b_path) {
  const auto a = h5::File::open_read_only(a_path);
  const auto b = h5::File::open_read_only(b_path);
  expect_same_table(a, b, "train/curve");
  expect_same_table(a, b, "eval/episodes");
  const auto x = numeric_arrays(a, "train/checkpoint");
  const auto y = numeric_arrays(b, "train/checkpoint");
  EXPECT_FALSE(x.empty()) << a_path;
  ASSERT_EQ(x.size(), y.size()) << a_path;
  for (const auto& [name, bytes] : x) {
    ASSERT_TRUE(y.count(name)) << name;
    EXPECT_TRUE(bytes == y.at(name)) << a_path << " " << name;
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

TEST(SweepArena, EveryCellGivesTheBitsOfTheSameRunAlone) {
  test::ScratchDir dir;
  // Six cells on two threads: two run at once, each on one thread of the arena, and at the
  // end the threads of finished cells take the last cells' parallel work.
  const auto sweep = test::run_uavmarl(
      "sweep" + kTiny + " --algo " + join(kAlgorithms) + " --seeds 0 --threads 2 --out swept",
      dir.path());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  EXPECT_NE(sweep.output.find("cells: 6 run"), std::string::npos) << sweep.output;
  EXPECT_NE(sweep.output.find("2 cells at once, 1 thread each, arena of 2"), std::string::npos)
      << sweep.output;
  for (const std::string& algo : kAlgorithms) {
    SCOPED_TRACE(algo);
    const std::string name = algo + "-n2-l0.2-s0.h5";
    const auto alone = test::run_uavmarl(
        "train" + kTiny + " --algo " + algo + " --seed 0 --threads 1 --out " + name, dir.path());
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    expect_same_results(dir.file("swept/" + name), dir.file(name));
  }
}

TEST(SweepArena, AsynchronousCellsKeepToTheirShareOfTheThreads) {
  test::ScratchDir dir;
  // Two asynchronous cells on four threads: a budget of 2 each (the learner's thread and one
  // actor thread), so the arena keeps 4 - 2 = 2 threads.
  const auto sweep = test::run_uavmarl(
      "sweep" + kTinyCells + " --algo impala,appo --threads 4 --out async", dir.path());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  EXPECT_NE(sweep.output.find("on 4 threads (2 cells at once, 2 threads each, arena of 2)"),
            std::string::npos)
      << sweep.output;
  for (const char* algo : {"impala", "appo"}) {
    const auto file =
        h5::File::open_read_only(dir.file(std::string("async/") + algo + "-n2-l0.2-s0.h5"));
    EXPECT_EQ(h5::read_int_attr(file, "threads"), 2) << algo;  // its budget, as recorded
  }
  // Lock-step cells take nothing off the arena.
  const auto lock_step =
      test::run_uavmarl("sweep" + kTiny + " --algo impala,appo --threads 4 --out lock", dir.path());
  ASSERT_EQ(lock_step.exit_code, 0) << lock_step.output;
  EXPECT_NE(lock_step.output.find("2 threads each, arena of 4"), std::string::npos)
      << lock_step.output;
}

}  // namespace
}  // namespace uavmarl
