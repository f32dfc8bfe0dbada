// `uavmarl serve --checkpoint FILE` and `uavmarl bench serve --checkpoint FILE` on a real
// checkpoint of every built-in algorithm and of the README's main job (with its budget cut):
// the live simulation steps with the trained policy, answers while it runs, and ends with
// 130 on SIGTERM. Serving a checkpoint once crashed at the first step, for every algorithm,
// because the trained policy outlived the checkpoint whose weights it reads, and no test
// served anything but a missing file.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/serve/http_client.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/core/serve/serve_log.h"
#include "tests/support/background_run.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::bound_port;
using test::read_text;
using test::run_uavmarl;
using test::ScratchDir;

struct Trained {
  const char* name;
  std::string train;  // `uavmarl train` arguments that write t.h5
  std::string world;  // the environment arguments serve needs to fit it
};

std::string tiny(const std::string& algo, const std::string& section) {
  return "train " + test::kTinyWorld + " --algo " + algo + " --" + section +
         ".hidden 16 --train.workers 1 --train.envs_per_worker 2 --train.env_steps 400 "
         "--episodes 1 --quiet --out t.h5";
}

const Trained kTrained[] = {
    {"ppo", tiny("ppo", "ppo") + " --ppo.train_batch_size 200 --ppo.minibatch_size 100",
     test::kTinyWorld},
    {"ppo_large",
     tiny("ppo-large", "ppo_large") +
         " --ppo_large.train_batch_size 200 --ppo_large.minibatch_size 100",
     test::kTinyWorld},
    {"ppo_lstm",
     "train " + test::kTinyWorld +
         " --algo ppo-lstm --ppo_lstm.hidden 16 --ppo_lstm.cell_size 8 "
         "--ppo_lstm.train_batch_size 200 --ppo_lstm.minibatch_size 100 --train.workers 1 "
         "--train.envs_per_worker 2 "
         "--train.env_steps 400 --episodes 1 --quiet --out t.h5",
     test::kTinyWorld},
    {"mappo", tiny("mappo", "mappo") + " --mappo.train_batch_size 200 --mappo.minibatch_size 100",
     test::kTinyWorld},
    {"a2c", tiny("a2c", "a2c"), test::kTinyWorld},
    {"impala", tiny("impala", "impala") + " --impala.train_batch_size 100", test::kTinyWorld},
    {"appo", tiny("appo", "appo") + " --appo.train_batch_size 100", test::kTinyWorld},
    // The main job's own configuration, its budget cut to one short iteration.
    {"main_job",
     std::string("train --config ") + UAVMARL_SOURCE_DIR +
         "/experiments/quick/ppo-brussels.ini --train.env_steps 2000 --ppo.train_batch_size 1000 "
         "--episodes 1 --quiet --out t.h5",
     std::string("--config ") + UAVMARL_SOURCE_DIR + "/experiments/quick/ppo-brussels.ini"},
};

class ServeCheckpoint : public ::testing::TestWithParam<Trained> {
 protected:
  void SetUp() override {
    const auto trained = run_uavmarl(GetParam().train + " 2>&1", dir_.path());
    ASSERT_EQ(trained.exit_code, 0) << trained.output;
  }
  ScratchDir dir_;
};

TEST_P(ServeCheckpoint, LiveSimulationStepsWithTheTrainedPolicy) {
  test::BackgroundRun run(
      "serve --checkpoint t.h5 " + GetParam().world + " --port 0 --serve.steps_per_second 200",
      dir_.path());
  int port = 0;
  ASSERT_TRUE(run.wait_until(
      [&] { return (port = bound_port(read_text(dir_.file("background.log")))) > 0; },
      std::chrono::seconds(60)))
      << read_text(dir_.file("background.log"));
  HttpClient client("127.0.0.1", port);
  // The clock runs: wait for the trained policy to have acted over many steps, asking the
  // state all along (the first step is where the freed weights were read).
  int64_t step = 0;
  int64_t episode_steps_seen = 0;
  ASSERT_TRUE(run.wait_until(
      [&] {
        const auto state = nlohmann::json::parse(client.get("/api/state").body);
        const int64_t now = state["step"].get<int64_t>();
        if (now != step) ++episode_steps_seen;
        step = now;
        return episode_steps_seen >= 20;
      },
      std::chrono::seconds(60)))
      << read_text(dir_.file("background.log"));
  EXPECT_EQ(run.signal_and_wait(SIGTERM), 130) << read_text(dir_.file("background.log"));
}

TEST_P(ServeCheckpoint, BenchServeRunsTheTrainedPolicy) {
  const auto r = run_uavmarl("bench serve --checkpoint t.h5 " + GetParam().world +
                                 " --serve.steps_per_second 50 --bench.serve_seconds 1 2>&1",
                             dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bench serve"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(EveryAlgorithm, ServeCheckpoint, ::testing::ValuesIn(kTrained),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace uavmarl
