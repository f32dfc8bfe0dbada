#include "core/sweep/axis.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/sweep/shard.h"
#include "tests/core/sweep/sweep_test_schema.h"

namespace uavmarl::sweep {
namespace {

using Values = std::vector<std::string>;

std::string usage_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UsageError";
  return "";
}

const config::KeySpec& spec(const config::Schema& schema, std::string_view key) {
  return *schema.find(key);
}

TEST(SweepAxis, ValuesAreValidatedAndCanonical) {
  const auto schema = testing::sweep_schema();
  EXPECT_EQ(parse_values(spec(schema, "fleet.size"), "4, 8,12", "--fleet"),
            (Values{"4", "8", "12"}));
  EXPECT_EQ(parse_values(spec(schema, "tasks.arrival_rate"), "0.20,.3", "--arrival-rate"),
            (Values{"0.2", "0.3"}));
  EXPECT_EQ(parse_values(spec(schema, "train.env_steps"), "2M,500k", "x"),
            (Values{"2000000", "500000"}));
  // '|' separates values that hold commas.
  EXPECT_EQ(parse_values(spec(schema, "ppo.hidden"), "64,64|128,128", "x"),
            (Values{"64,64", "128,128"}));
}

TEST(SweepAxis, BadListsNameTheKeyAndTheValue) {
  const auto schema = testing::sweep_schema();
  const auto& fleet = spec(schema, "fleet.size");
  EXPECT_NE(usage_error([&] { parse_values(fleet, "", "--fleet"); }).find("empty"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_values(fleet, " ", "--fleet"); }).find("empty"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_values(fleet, "4,,8", "--fleet"); }).find("empty item"),
            std::string::npos);
  const std::string bad = usage_error([&] { parse_values(fleet, "4,0", "--fleet"); });
  EXPECT_NE(bad.find("fleet.size"), std::string::npos) << bad;
  EXPECT_NE(bad.find("'0'"), std::string::npos) << bad;
  EXPECT_NE(usage_error([&] { parse_values(fleet, "4,x", "--fleet"); }).find("'x'"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_values(fleet, "8,8", "--fleet"); }).find("twice"),
            std::string::npos);
}

TEST(SweepAxis, SeedsTakeRangesAndLists) {
  const auto schema = testing::sweep_schema();
  const auto& seed = spec(schema, "run.seed");
  EXPECT_EQ(parse_seed_values(seed, "0-4", "--seeds"), (Values{"0", "1", "2", "3", "4"}));
  EXPECT_EQ(parse_seed_values(seed, "0,1,2", "--seeds"), (Values{"0", "1", "2"}));
  EXPECT_EQ(parse_seed_values(seed, "0-2,7", "--seeds"), (Values{"0", "1", "2", "7"}));
  EXPECT_EQ(parse_seed_values(seed, "5", "--seeds"), (Values{"5"}));
  EXPECT_NE(usage_error([&] { parse_seed_values(seed, "4-2", "--seeds"); }).find("empty"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_seed_values(seed, "0-a", "--seeds"); }).find("range"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_seed_values(seed, "-1", "--seeds"); }).find("run.seed"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_seed_values(seed, "0-2,1", "--seeds"); }).find("twice"),
            std::string::npos);
}

TEST(SweepAxis, AnAxisNamesAKeyAndItsValues) {
  const auto schema = testing::sweep_schema();
  const Axis axis = parse_axis(schema, "ppo.lr=1e-3,3e-4", "--axis");
  EXPECT_EQ(axis.key, "ppo.lr");
  EXPECT_EQ(axis.values, (Values{"0.001", "3e-04"}));
  EXPECT_EQ(format_axis(axis), "ppo.lr=0.001,3e-04");
  EXPECT_EQ(format_axis(parse_axis(schema, "ppo.hidden=64,64|32", "x")), "ppo.hidden=64,64|32");

  const std::string unknown = usage_error([&] { parse_axis(schema, "flet.size=4", "--axis"); });
  EXPECT_NE(unknown.find("unknown key 'flet.size'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean fleet.size"), std::string::npos) << unknown;
  EXPECT_NE(usage_error([&] { parse_axis(schema, "fleet.size", "--axis"); }).find("KEY=V1,V2"),
            std::string::npos);
  EXPECT_NE(usage_error([&] { parse_axis(schema, "fleet.size=", "--axis"); }).find("empty"),
            std::string::npos);
}

TEST(SweepAxis, AnAxisListIsSeparatedBySpacesOrSemicolons) {
  const auto schema = testing::sweep_schema();
  const auto axes =
      parse_axis_list(schema, " ppo.lr=1e-3,3e-4  train.workers=2,4;grid.width=8 ", "sweep.axis");
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[1].key, "train.workers");
  EXPECT_EQ(axes[2].values, (Values{"8"}));
  EXPECT_TRUE(parse_axis_list(schema, "", "sweep.axis").empty());
}

TEST(SweepShard, ParsesIOverN) {
  const Shard shard = parse_shard("1/3");
  EXPECT_EQ(shard.index, 1);
  EXPECT_EQ(shard.count, 3);
  EXPECT_TRUE(shard.contains(4));
  EXPECT_FALSE(shard.contains(3));
  EXPECT_TRUE(parse_shard("0/1").contains(17));
}

TEST(SweepShard, RefusesBadShards) {
  EXPECT_NE(usage_error([] { parse_shard("3/2"); }).find("0..1"), std::string::npos);
  EXPECT_NE(usage_error([] { parse_shard("2/2"); }).find("0..1"), std::string::npos);
  EXPECT_NE(usage_error([] { parse_shard("0/0"); }).find("at least 1"), std::string::npos);
  for (const char* bad : {"-1/2", "a/b", "1", "1/", "/2", "1/2/3", "1.0/2", " 1/2", "1/-2"}) {
    EXPECT_NE(usage_error([&] { parse_shard(bad); }).find("I/N"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace uavmarl::sweep
