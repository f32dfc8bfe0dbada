// The other commands end to end: list, scenario, bench, help, plug-in loading.
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::run_uavmarl;
using test::ScratchDir;

std::string fixture(const char* name) {
  return std::string(UAVMARL_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}

TEST(ListCommand, ShowsTheDefaultPlugins) {
  const auto r = run_uavmarl("list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("greedy"), std::string::npos);
  EXPECT_NE(r.output.find("random"), std::string::npos);
  EXPECT_NE(r.output.find("libuavmarl_greedy.so"), std::string::npos);
}

TEST(PluginLoading, AGoodPluginRegistersAPolicyThatEvalCanRun) {
  ScratchDir dir;
  const auto listed = run_uavmarl("list --plugin " + fixture("extra_policy"));
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("always-north"), std::string::npos);
  const auto r = run_uavmarl("eval --plugin " + fixture("extra_policy") +
                                 " --policy always-north --episodes 3 --out n.h5 --quiet",
                             dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(PluginLoading, APluginAlgorithmReusesTheSharedAlgorithmLibrary) {
  ScratchDir dir;
  const std::string plugin = " --plugin " + fixture("reused_ppo");
  const auto listed = run_uavmarl("list" + plugin);
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("ppo-plugin"), std::string::npos) << listed.output;
  const std::string world = std::string(" --config ") + UAVMARL_SOURCE_DIR +
                            "/tests/algorithms/data/tiny.ini --scenario " + UAVMARL_SOURCE_DIR +
                            "/tests/algorithms/data/tiny_scenario.csv";
  const auto trained = run_uavmarl("train" + plugin + world +
                                       " --algo ppo-plugin --ppo_plugin.train_batch_size 200 "
                                       "--ppo_plugin.minibatch_size 50 --ppo_plugin.hidden 16 "
                                       "--train.env_steps 400 --episodes 2 --quiet --out p.h5",
                                   dir.path());
  EXPECT_EQ(trained.exit_code, 0) << trained.output;
  // Its keys live in its own section: tuning ppo does not reach it.
  const auto wrong = run_uavmarl(
      "train" + plugin + world + " --algo ppo-plugin --ppo_plugin.lr -1 --quiet --out q.h5",
      dir.path());
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("ppo_plugin.lr"), std::string::npos) << wrong.output;
}

TEST(PluginLoading, BrokenPluginsAreRefusedByName) {
  ScratchDir dir;
  dir.write("not_a_library.so", "plain text");
  const struct {
    std::string path;
    const char* expected;
  } cases[] = {
      {fixture("no_entry"), "no entry point"},
      {fixture("wrong_version"), "API version"},
      {fixture("duplicate_greedy"), "already registered"},
      {dir.file("not_a_library.so"), "cannot load"},
      {dir.file("absent.so"), "does not exist"},
  };
  for (const auto& c : cases) {
    const auto r = run_uavmarl("list --plugin " + c.path);
    EXPECT_EQ(r.exit_code, 2) << c.path << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.path), std::string::npos) << r.output;
  }
}

TEST(ScenarioCommand, DrawsTheBrusselsGridAndTable) {
  const auto r = run_uavmarl("scenario");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("UZ Brussel"), std::string::npos);
  EXPECT_NE(r.output.find("CHU Saint-Pierre"), std::string::npos);
  EXPECT_NE(r.output.find("30x30"), std::string::npos);
  EXPECT_EQ(r.output.find("Edith Cavell"), std::string::npos) << "spare facilities are not used";
}

TEST(ScenarioCommand, PaperTablePresetUsesFourClinics) {
  const auto r = run_uavmarl("scenario --preset paper-table");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 depots, 4 clinics"), std::string::npos) << r.output;
}

TEST(BenchCommand, EnvSuitePrintsThroughput) {
  const auto r =
      run_uavmarl("bench env --bench.env_steps 20 --bench.envs 4 --repeats 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("env_step_with_obs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("agent_steps/s"), std::string::npos);
}

TEST(BenchCommand, NnSuitePrintsSgdCeilingAndActing) {
  const auto r = run_uavmarl("bench nn --repeats 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* figure : {"ppo_sgd", "matmul_ceiling", "adam_step", "acting_step_8_uavs"}) {
    EXPECT_NE(r.output.find(figure), std::string::npos) << r.output;
  }
  // With both precisions: their ratio, and the bound fp32 optimizer state leaves it.
  if (r.output.find("precisions: f32, bf16") != std::string::npos) {
    EXPECT_NE(r.output.find("ppo_sgd_bf16_over_f32"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ppo_sgd_bf16_bound_over_f32"), std::string::npos) << r.output;
  }
}

TEST(BenchCommand, NnSuiteTakesTheMinibatch) {
  const auto r = run_uavmarl("bench nn --repeats 1 --bench.nn_minibatch 512");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("minibatch 512"), std::string::npos) << r.output;
  EXPECT_EQ(run_uavmarl("bench nn --repeats 1 --bench.nn_minibatch 0").exit_code, 2);
}

TEST(BenchCommand, UnknownSuiteIsUsageError) {
  const auto r = run_uavmarl("bench gpu");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("suites are: env, nn"), std::string::npos) << r.output;
}

TEST(HelpCommand, ListsKeysWithDefaultsAndUnits) {
  const auto r = run_uavmarl("help eval");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fleet.size"), std::string::npos);
  EXPECT_NE(r.output.find("comm.range_m"), std::string::npos);
  const auto bare = run_uavmarl("");
  EXPECT_EQ(bare.exit_code, 2);
}

}  // namespace
}  // namespace uavmarl
