// What the algorithms' mixed-precision tests share (nn.precision = bf16,
// core/nn/precision.h): the skip where the CPU cannot run bf16, the comparison of a bf16
// run's first iteration with the same run in f32, and checkpoints evaluated in the other
// precision. The tiny world's runs act on 2 UAVs and sample on at most 16 columns, batches
// that stay fp32 in either precision (core/nn/gemm.h, kFp32MaxBatch): bf16 shows in the
// learner's products only.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/table_io.h"
#include "core/nn/precision.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl::test {

inline bool cpu_runs_bf16() { return nn::detected_cpu_features().bf16_usable(); }

#define SKIP_WITHOUT_BF16()                                                                   \
  if (!::uavmarl::test::cpu_runs_bf16()) {                                                    \
    GTEST_SKIP() << "this CPU cannot run bf16 (" << nn::detected_cpu_features().isa() << ")"; \
  }

// `uavmarl train ARGUMENTS --nn.precision P --out P.h5` in DIR for P = f32 and bf16.
inline void train_in_both_precisions(const ScratchDir& dir, const std::string& arguments) {
  for (const char* precision : {"f32", "bf16"}) {
    const auto r = run_uavmarl(
        "train " + arguments + " --nn.precision " + precision + " --out " + precision + ".h5",
        dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
}

// The first learning-curve row of DIR/bf16.h5 against DIR/f32.h5 (the same seeded run):
// every loss differs in its bits, which only the bf16 products can cause, and lies within
// TOLERANCE x max(1, |f32|) of f32's; relative where a loss is large (IMPALA's value loss
// is in the hundreds), absolute where it is near zero (PPO's policy loss on standardised
// advantages is about 0.01).
inline void expect_first_iteration_close(const ScratchDir& dir, double tolerance) {
  auto f32 = h5::File::open_read_only(dir.file("f32.h5"));
  auto bf16 = h5::File::open_read_only(dir.file("bf16.h5"));
  EXPECT_EQ(h5::read_string_attr(f32, "nn_precision"), "f32");
  EXPECT_EQ(h5::read_string_attr(bf16, "nn_precision"), "bf16");
  for (const char* field : {"policy_loss", "value_loss", "entropy"}) {
    const double want = h5::read_column<double>(f32, "train/curve", field).at(0);
    const double got = h5::read_column<double>(bf16, "train/curve", field).at(0);
    EXPECT_NE(std::memcmp(&got, &want, sizeof(double)), 0) << field << ": bf16 not used?";
    EXPECT_LE(std::abs(got - want), tolerance * std::max(1.0, std::abs(want)))
        << field << ": bf16 " << got << ", f32 " << want;
  }
}

// Each of DIR/f32.h5 and DIR/bf16.h5 (trained with seed 5 and EPISODES final episodes)
// evaluated with `eval --checkpoint` in the other precision: the result records the
// precision that ran, and, as the weights are fp32 masters and acting on 2 UAVs is fp32 in
// either precision, repeats the file's own final evaluation exactly.
inline void expect_checkpoints_evaluate_in_the_other_precision(const ScratchDir& dir,
                                                               int episodes) {
  for (const auto& [trained, other] : {std::pair{"bf16", "f32"}, std::pair{"f32", "bf16"}}) {
    expect_checkpoint_repeats_its_evaluation(dir, std::string(trained) + ".h5", episodes,
                                             std::string(" --nn.precision ") + other);
    if (::testing::Test::HasFatalFailure()) return;
    auto file = h5::File::open_read_only(dir.file("again.h5"));
    EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), other);
  }
}

}  // namespace uavmarl::test
