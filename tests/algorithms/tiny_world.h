// The learning tests' world (tests/algorithms/data: 10 x 10 cells, 2 UAVs, 1 depot, 2
// clinics, 5 deliveries to finish) and what they read back from result files. Random play
// earns about -290 there and never succeeds; greedy earns about +290 with 100% success.
#pragma once

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/support/run_command.h"

namespace uavmarl::test {

inline const std::string kTinyWorld =
    std::string("--config ") + UAVMARL_SOURCE_DIR + "/tests/algorithms/data/tiny.ini --scenario " +
    UAVMARL_SOURCE_DIR + "/tests/algorithms/data/tiny_scenario.csv";

// An attribute of /eval/summary of the result file PATH.
inline double eval_summary(const std::string& path, const std::string& attr) {
  auto file = h5::File::open_read_only(path);
  return h5::read_double_attr(h5::open_group(file, "eval/summary"), attr);
}

// Removes LINE ("key = value\n") of [SECTION] from the configuration stored in the result
// file PATH, as in a file written before that key existed. False when it is not there.
inline bool erase_stored_config_line(const std::string& path, const std::string& section,
                                     const std::string& line) {
  auto file = h5::File::open_read_write(path);
  std::string config = h5::read_string_attr(file, "config");
  const size_t start = config.find("[" + section + "]");
  const size_t at = start == std::string::npos ? start : config.find(line, start);
  if (at == std::string::npos) return false;
  config.erase(at, line.size());
  h5::write_string_attr(file, "config", config);
  return true;
}

// `uavmarl train ARGUMENTS` in DIR twice, with --threads 1 into t1.h5 and --threads 2 into
// t2.h5: the pair expect_same_curve_bits compares.
inline void train_on_one_and_two_threads(const ScratchDir& dir, const std::string& arguments) {
  for (const char* threads : {"1", "2"}) {
    const auto r = run_uavmarl(
        "train " + arguments + " --threads " + threads + " --out t" + threads + ".h5", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
}

// The learning curves of DIR/t1.h5 and DIR/t2.h5 (the same run on 1 and 2 threads) agree
// bit for bit in the return, the losses and MORE_FIELDS, over ROWS rows.
inline void expect_same_curve_bits(const ScratchDir& dir, size_t rows,
                                   const std::vector<std::string>& more_fields = {}) {
  auto one = h5::File::open_read_only(dir.file("t1.h5"));
  auto two = h5::File::open_read_only(dir.file("t2.h5"));
  std::vector<std::string> fields = {"episode_return_mean", "policy_loss", "value_loss", "kl",
                                     "entropy"};
  fields.insert(fields.end(), more_fields.begin(), more_fields.end());
  for (const std::string& field : fields) {
    const auto a = h5::read_column<double>(one, "train/curve", field);
    const auto b = h5::read_column<double>(two, "train/curve", field);
    ASSERT_EQ(a.size(), rows) << field;
    ASSERT_EQ(b.size(), rows) << field;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0) << field << " row " << k;
    }
  }
}

// `uavmarl eval --checkpoint FILE` on the tiny world in DIR (EPISODES episodes, seed 5, and
// EXTRA arguments) into DIR/again.h5: it must succeed and repeat FILE's own final
// evaluation (trained with seed 5 and as many episodes) exactly.
inline void expect_checkpoint_repeats_its_evaluation(const ScratchDir& dir, const std::string& file,
                                                     int episodes, const std::string& extra = "") {
  const auto again =
      run_uavmarl("eval --checkpoint " + file + " " + kTinyWorld + extra + " --episodes " +
                      std::to_string(episodes) + " --seed 5 --quiet --out again.h5 --overwrite",
                  dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(eval_summary(dir.file("again.h5"), "episode_return_mean"),
            eval_summary(dir.file(file), "episode_return_mean"))
      << file << " evaluated again" << extra;
}

struct VersusRandom {
  double learned_return = 0, random_return = 0;
  double learned_success = 0, random_success = 0;
};

// `uavmarl train` with TRAIN_ARGUMENTS on the tiny world into DIR/learned.h5, its final
// evaluation over EPISODES episodes, and the random policy's over the same episodes
// (seed 5). A failed command fails the test and returns NaNs.
inline VersusRandom train_versus_random(const ScratchDir& dir, const std::string& train_arguments,
                                        int episodes = 200) {
  VersusRandom v;
  const std::string count = " --episodes " + std::to_string(episodes);
  std::string train =
      with_option("train " + kTinyWorld + " " + train_arguments + count, "seed", "5");
  if (train.find(" --quiet") == std::string::npos) train += " --quiet";
  const auto trained = run_uavmarl(train + " --out learned.h5", dir.path());
  const auto random = run_uavmarl(
      "eval " + kTinyWorld + " --policy random" + count + " --seed 5 --quiet --out random.h5",
      dir.path());
  EXPECT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_EQ(random.exit_code, 0) << random.output;
  if (trained.exit_code != 0 || random.exit_code != 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  v.learned_return = eval_summary(dir.file("learned.h5"), "episode_return_mean");
  v.random_return = eval_summary(dir.file("random.h5"), "episode_return_mean");
  v.learned_success = eval_summary(dir.file("learned.h5"), "success_mean");
  v.random_success = eval_summary(dir.file("random.h5"), "success_mean");
  return v;
}

}  // namespace uavmarl::test
