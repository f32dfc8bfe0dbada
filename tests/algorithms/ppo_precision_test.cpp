// nn.precision = auto and bf16 by the CPU, through ppo on the tiny world: where the CPU
// lacks bf16 dot products (avx512_bf16 or AMX), bf16 is refused with exit code 2 and auto
// falls back to f32; where it has them, auto is bf16. What every learner does in bf16 is tested in
// bf16_algorithms_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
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

// Runs everywhere: on a CPU without bf16 dot products bf16 is refused and auto is f32;
// with them, auto is bf16. The refusal itself is tested with injected CPU features in
// precision_test.cpp.
TEST(PpoPrecision, AutoResolvesByTheCpuAndBf16NeedsBf16DotProducts) {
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
    EXPECT_NE(bf16.output.find("avx512_bf16"), std::string::npos) << bf16.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.h5")));
  }
}

// f32_onednn, on every CPU: the result file says so, the curve has the same bits on 1 and 2
// threads, and its first iteration's losses are fp32's up to the order of the sums.
TEST(PpoPrecision, F32OnednnIsReproducibleAcrossThreadsAndCloseToF32) {
  test::ScratchDir dir;
  const std::string run = kTinyWorld + kTinyPpo + " --train.env_steps 4000 --episodes 2";
  test::train_on_one_and_two_threads(dir, run + " --nn.precision f32_onednn");
  test::expect_same_curve_bits(dir, 2);
  auto file = h5::File::open_read_only(dir.file("t1.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "f32_onednn");
  const auto reference = test::run_uavmarl("train " + run + " --out f32.h5", dir.path());
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  auto f32 = h5::File::open_read_only(dir.file("f32.h5"));
  for (const char* field : {"policy_loss", "value_loss"}) {
    const double a = h5::read_column<double>(file, "train/curve", field)[0];
    const double b = h5::read_column<double>(f32, "train/curve", field)[0];
    EXPECT_NEAR(a, b, 1e-3 * std::abs(b)) << field;
  }
}

}  // namespace
}  // namespace uavmarl
