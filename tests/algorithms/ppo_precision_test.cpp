// nn.precision = auto and bf16 by the CPU, through ppo on the tiny world: where the CPU
// lacks AMX, bf16 is refused with exit code 2 and auto falls back to f32; with AMX, auto is
// bf16. What every learner does in bf16 is tested in bf16_algorithms_test.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/table_io.h"
#include "core/nn/precision.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyPpo =
    " --algo ppo --ppo.lr 1e-3 --ppo.hidden 64,64 --ppo.num_epochs 8 --ppo.train_batch_size 2000 "
    "--train.workers 4 --quiet --seed 5";

// Runs everywhere: on a CPU without AMX bf16 is refused and auto is f32; with AMX, auto is
// bf16. The refusal itself is tested with injected CPU features in precision_test.cpp.
TEST(PpoPrecision, AutoResolvesByTheCpuAndBf16NeedsAmx) {
  test::ScratchDir dir;
  const auto bf16 =
      test::run_uavmarl("train " + kTinyWorld + kTinyPpo +
                            " --nn.precision bf16 --train.env_steps 2000 --episodes 2 --out b.h5",
                        dir.path());
  const auto automatic =
      test::run_uavmarl("train " + kTinyWorld + kTinyPpo +
                            " --nn.precision auto --train.env_steps 2000 --episodes 2 --out a.h5",
                        dir.path());
  ASSERT_EQ(automatic.exit_code, 0) << automatic.output;
  auto file = h5::File::open_read_only(dir.file("a.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), test::cpu_runs_bf16() ? "bf16" : "f32");
  if (test::cpu_runs_bf16()) {
    EXPECT_EQ(bf16.exit_code, 0) << bf16.output;
  } else {
    EXPECT_EQ(bf16.exit_code, 2) << bf16.output;
    EXPECT_NE(bf16.output.find("amx_bf16"), std::string::npos) << bf16.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.h5")));
  }
}

}  // namespace
}  // namespace uavmarl
