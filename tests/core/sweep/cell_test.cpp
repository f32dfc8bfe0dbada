#include "core/sweep/cell.h"

#include <gtest/gtest.h>

#include "core/config/ini_source.h"
#include "core/error.h"
#include "core/sweep/config_difference.h"
#include "tests/core/sweep/sweep_test_schema.h"

namespace uavmarl::sweep {
namespace {

config::Config config_from(const std::string& ini) {
  config::Config config(testing::sweep_schema());
  config::apply_ini_text(config, ini, "test.ini");
  return config;
}

SweepSpec spec_of(const config::Config& config, const std::vector<std::string>& axes = {}) {
  return sweep_spec_from(config, axes, testing::sweep_registry());
}

std::string usage_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UsageError";
  return "";
}

TEST(SweepCells, EnumerateWithTheLastAxisFastest) {
  const auto config = config_from(
      "[sweep]\nalgo = ppo,greedy\nfleet = 4,8\nseeds = 0-1\naxis = ppo.lr=1e-3,3e-4\n");
  const SweepSpec spec = spec_of(config);
  ASSERT_EQ(spec.cell_count(), 16u);
  const auto cells = enumerate_cells(config, spec, "out");
  ASSERT_EQ(cells.size(), 16u);
  EXPECT_EQ(cells[0].name, "ppo-n4-l0.2-s0_ppo.lr-0.001");
  EXPECT_EQ(cells[1].name, "ppo-n4-l0.2-s1_ppo.lr-0.001");
  EXPECT_EQ(cells[2].name, "ppo-n4-l0.2-s0_ppo.lr-3e-04");
  EXPECT_EQ(cells[4].name, "ppo-n8-l0.2-s0_ppo.lr-0.001");
  EXPECT_EQ(cells[8].name, "greedy-n4-l0.2-s0_ppo.lr-0.001");
  EXPECT_EQ(cells[15].name, "greedy-n8-l0.2-s1_ppo.lr-3e-04");
  for (size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].index, i);
  EXPECT_EQ(cells[2].key, "algo=ppo fleet=4 arrival_rate=0.2 seed=0 ppo.lr=3e-04");
  EXPECT_EQ(cells[2].path, std::filesystem::path("out/ppo-n4-l0.2-s0_ppo.lr-3e-04.h5"));
}

TEST(SweepCells, ACellIsOneRunOfTheBaseConfiguration) {
  const auto config = config_from(
      "[sweep]\nalgo = ppo,greedy\nfleet = 4,8\n[grid]\nwidth = 30\n[eval]\nepisodes = 7\n");
  const auto cells = enumerate_cells(config, spec_of(config), "out");
  ASSERT_EQ(cells.size(), 4u);
  const config::Config& learning = cells[1].config;
  EXPECT_EQ(cells[1].kind, CellKind::kLearning);
  EXPECT_EQ(learning.get_string("train.algo"), "ppo");
  EXPECT_EQ(learning.get_int("fleet.size"), 8);
  EXPECT_EQ(learning.get_int("grid.width"), 30);
  EXPECT_EQ(learning.get_count("eval.episodes"), 7);
  EXPECT_EQ(learning.get_string("run.out"), "out/ppo-n8-l0.2-s0.h5");
  // The lists belong to the sweep, not to one of its runs.
  EXPECT_TRUE(learning.is_default("sweep.algo"));
  EXPECT_TRUE(learning.is_default("sweep.fleet"));
  EXPECT_EQ(cells[2].kind, CellKind::kHeuristic);
  EXPECT_EQ(cells[2].config.get_string("eval.policy"), "greedy");
  EXPECT_EQ(cells[2].fleet_size, 4);
}

TEST(SweepCells, UnsetListsTakeTheSingleValueOfTheirKey) {
  const auto config = config_from("[train]\nalgo = ppo\n[fleet]\nsize = 6\n[run]\nseed = 3\n");
  const auto cells = enumerate_cells(config, spec_of(config), "out");
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].name, "ppo-n6-l0.2-s3");
}

TEST(SweepCells, AnAxisOverFleetSizeIsTheFleetList) {
  const auto config = config_from("[sweep]\nalgo = greedy\n");
  const auto spec = spec_of(config, {"fleet.size=2,3"});
  EXPECT_EQ(spec.fleet.values, (std::vector<std::string>{"2", "3"}));
  EXPECT_TRUE(spec.extra.empty());
  const auto twice = config_from("[sweep]\nalgo = greedy\nfleet = 4\n");
  EXPECT_NE(usage_error([&] { spec_of(twice, {"fleet.size=2,3"}); }).find("swept twice"),
            std::string::npos);
}

TEST(SweepCells, CommandLineAxesReplaceTheFilesAxisOfTheSameKey) {
  const auto config = config_from("[sweep]\nalgo = ppo\naxis = ppo.lr=1e-3 grid.width=8,9\n");
  const auto spec = spec_of(config, {"ppo.lr=0.1,0.2", "train.workers=2"});
  ASSERT_EQ(spec.extra.size(), 3u);
  EXPECT_EQ(spec.extra[0].key, "ppo.lr");
  EXPECT_EQ(spec.extra[0].values, (std::vector<std::string>{"0.1", "0.2"}));
  EXPECT_EQ(spec.extra[2].key, "train.workers");
  EXPECT_NE(usage_error([&] {
              spec_of(config, {"ppo.lr=1", "ppo.lr=2"});
            }).find("two --axis"),
            std::string::npos);
}

TEST(SweepCells, RefusesWhatASweepCannotSweep) {
  const auto config = config_from("[sweep]\nalgo = greedy\n");
  for (const char* axis : {"run.threads=1,2", "run.out=a,b", "train.algo=ppo", "sweep.seeds=1"}) {
    EXPECT_NE(usage_error([&] { spec_of(config, {axis}); }).find("cannot be swept"),
              std::string::npos)
        << axis;
  }
  const auto unknown = config_from("[sweep]\nalgo = ppo,greedyy\n");
  const std::string message = usage_error([&] { spec_of(unknown); });
  EXPECT_NE(message.find("'greedyy'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean greedy"), std::string::npos) << message;
  const auto empty = config_from("[sweep]\nfleet =\n");
  EXPECT_NE(usage_error([&] { spec_of(empty); }).find("empty"), std::string::npos);
  const auto bad = config_from("[sweep]\narrival_rate = 0.1,2\n");
  const std::string range = usage_error([&] { spec_of(bad); });
  EXPECT_NE(range.find("tasks.arrival_rate"), std::string::npos) << range;
  EXPECT_NE(range.find("'2'"), std::string::npos) << range;
}

TEST(SweepCells, NamesAreFilesystemSafeAndUnique) {
  EXPECT_EQ(filesystem_safe("a b/c:d,e=f"), "a_b_c_d_e_f");
  EXPECT_EQ(cell_name("ppo", "8", "0.2", "0", {{"ppo.hidden", "64,64"}}),
            "ppo-n8-l0.2-s0_ppo.hidden-64_64");
  const auto config = config_from("[sweep]\nalgo = greedy\n");
  const std::string clash = usage_error(
      [&] { enumerate_cells(config, spec_of(config, {"scenario.file=a b|a_b"}), "out"); });
  EXPECT_NE(clash.find("would both write"), std::string::npos) << clash;
}

TEST(SweepCells, CanonicalListsMakeTwoSpellingsOneSweep) {
  auto a = config_from("[sweep]\nalgo = greedy\nseeds = 0-2\nfleet = 4, 08\n");
  auto b = config_from("[sweep]\nalgo = greedy\nseeds = 0,1,2\nfleet = 4,8\n");
  store_canonical(a, spec_of(a));
  store_canonical(b, spec_of(b));
  EXPECT_FALSE(first_difference(a, b).has_value());
  EXPECT_EQ(a.get_string("sweep.seeds"), "0,1,2");
}

TEST(SweepConfigDifference, NamesTheFirstDifferingKeyAndIgnoresHowCellsRun) {
  auto a = config_from("[fleet]\nsize = 8\n[run]\nthreads = 2\n");
  auto b = config_from("[fleet]\nsize = 8\n[run]\nthreads = 6\nquiet = true\nout = x.h5\n");
  EXPECT_FALSE(first_difference(a, b).has_value());
  auto c = config_from("[fleet]\nsize = 12\n[grid]\nwidth = 9\n");
  const auto difference = first_difference(a, c);
  ASSERT_TRUE(difference.has_value());
  EXPECT_EQ(difference->key, "grid.width");  // grid comes before fleet in the schema
  EXPECT_EQ(difference->wanted, "9");
  const auto unknown = stored_difference("[nope]\nkey = 1\n", a, "f.h5");
  ASSERT_TRUE(unknown.has_value());
  EXPECT_EQ(unknown->key, "nope.key");
  const std::string message = mismatch_message("f.h5", *difference);
  EXPECT_NE(message.find("different sweep configuration"), std::string::npos);
  EXPECT_NE(message.find("grid.width"), std::string::npos);
}

}  // namespace
}  // namespace uavmarl::sweep
