// experiments/slurm/sweep-array.sbatch outside Slurm, with the variables Slurm would set: it
// passes the sweep's arguments through with --threads from --cpus-per-task and --shard
// from the array, runs the real sweep's shard, and refuses (exit 2, saying why) to run
// outside an array or in an array whose task ids are not 0..N-1. The Slurm test
// (tests/slurm/slurm_sweep_test.py) submits the same file to a real scheduler.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;

const std::string kScript =
    std::string(UAVMARL_SOURCE_DIR) + "/experiments/slurm/sweep-array.sbatch";

// The script as an array task would run it: ENVIRONMENT, then bash SCRIPT ARGUMENTS.
test::CommandResult run_task(const std::string& environment, const std::string& arguments,
                             const std::string& directory = ".") {
  return test::run_shell("cd '" + directory + "' && env -u SLURM_ARRAY_TASK_ID " + environment +
                         " bash '" + kScript + "' " + arguments + " 2>&1");
}

std::string array_task(int id, int min, int max, int count) {
  return "SLURM_ARRAY_JOB_ID=7 SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
         " SLURM_ARRAY_TASK_MIN=" + std::to_string(min) +
         " SLURM_ARRAY_TASK_MAX=" + std::to_string(max) +
         " SLURM_ARRAY_TASK_COUNT=" + std::to_string(count);
}

TEST(SweepArrayScript, PassesTheSweepArgumentsWithThreadsAndShardFromSlurm) {
  const auto r = run_task(array_task(2, 0, 3, 4) + " SLURM_CPUS_PER_TASK=8 UAVMARL=echo",
                          "--config my-sweep.ini --algo ppo");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("job 7_2, shard 2/4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sweep --config my-sweep.ini --algo ppo --threads 8 --shard 2/4"),
            std::string::npos)
      << r.output;
}

TEST(SweepArrayScript, RunsItsShardOfARealSweep) {
  const test::ScratchDir dir;
  const auto r = run_task(
      array_task(1, 0, 1, 2) + " UAVMARL='" UAVMARL_BINARY "'",
      test::kTinyWorld + " --algo greedy --fleet 2,3 --seeds 0-1 --episodes 2 --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Cells 0..3 are fleet 2 seeds 0, 1 and fleet 3 seeds 0, 1: shard 1/2 runs 1 and 3.
  const std::string out = dir.path() + "/results/default/";
  EXPECT_FALSE(fs::exists(out + "greedy-n2-l0.2-s0.h5")) << r.output;
  EXPECT_TRUE(fs::exists(out + "greedy-n2-l0.2-s1.h5")) << r.output;
  EXPECT_FALSE(fs::exists(out + "greedy-n3-l0.2-s0.h5")) << r.output;
  EXPECT_TRUE(fs::exists(out + "greedy-n3-l0.2-s1.h5")) << r.output;
}

TEST(SweepArrayScript, RefusesToRunOutsideAnArray) {
  const auto r = run_task("UAVMARL=echo", "--config my-sweep.ini");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not an array task"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("sweep --config"), std::string::npos) << r.output;
}

TEST(SweepArrayScript, RefusesAnArrayWhoseIdsAreNotZeroToNMinusOne) {
  // 1-4 would leave the cells of shard 0 unrun; 0-6:2 those of the odd shards.
  for (const std::string& task : {array_task(1, 1, 4, 4), array_task(2, 0, 6, 4)}) {
    const auto r = run_task(task + " UAVMARL=echo", "--config my-sweep.ini");
    EXPECT_EQ(r.exit_code, 2) << task << "\n" << r.output;
    EXPECT_NE(r.output.find("--array must be 0-<N-1> with step 1"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("sweep --config"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace uavmarl
