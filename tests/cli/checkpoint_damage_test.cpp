// Damaged training results: NaN weights, an infinite optimizer moment, NaN normaliser
// moments, a result file cut to half its size. `eval --checkpoint` and `train --resume`
// refuse each with exit 2 naming the file and what is damaged, instead of evaluating a
// policy that delivers nothing or calling a cut file "finished".
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::kTinyWorld;
using test::run_uavmarl;
using test::ScratchDir;

// A short finished ppo run with both normalisers, written once for the suite.
const std::string& trained_file() {
  static ScratchDir* dir = new ScratchDir;
  static const std::string path = [] {
    const auto r = run_uavmarl("train " + kTinyWorld +
                                   " --algo ppo --ppo.hidden 16,16 --ppo.num_epochs 1 "
                                   "--ppo.train_batch_size 500 --train.workers 1 "
                                   "--train.envs_per_worker 2 --train.env_steps 1000 "
                                   "--ppo.vf_normalize true --ppo.obs_normalize true "
                                   "--episodes 2 --seed 3 --quiet --out run.h5",
                               dir->path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir->file("run.h5");
  }();
  return path;
}

// A copy of the trained file at DIR/NAME with PYTHON run on its h5py File f.
void damaged_copy(const ScratchDir& dir, const std::string& name, const std::string& python) {
  const std::string copy = dir.file(name);
  fs::copy_file(trained_file(), copy);
  const auto py =
      test::run_shell("/usr/bin/python3 -c \"import h5py, numpy as np; f = h5py.File('" + copy +
                      "', 'r+'); " + python + "\" 2>&1");
  ASSERT_EQ(py.exit_code, 0) << py.output;
}

// Sets element 0 of every dataset of the checkpoint whose path holds PART to VALUE.
std::string poison(const std::string& part, const std::string& value) {
  return "names = []; f['train/checkpoint'].visititems(lambda n, o: names.append(n) if "
         "isinstance(o, h5py.Dataset) and '" +
         part + "' in n else None); assert names, 'no " + part +
         "'; [f['train/checkpoint/' + n].__setitem__(tuple([0] * f['train/checkpoint/' + "
         "n].ndim), " +
         value + ") for n in names]";
}

TEST(CheckpointDamage, EvalRefusesNonFiniteWeights) {
  ScratchDir dir;
  damaged_copy(dir, "nan.h5", poison("actor/0/weight", "np.nan"));
  const auto r = run_uavmarl(
      "eval " + kTinyWorld + " --checkpoint nan.h5 --episodes 1 --out e.h5 --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nan.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("actor/0/weight"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("NaN"), std::string::npos) << r.output;
}

TEST(CheckpointDamage, EvalRefusesNonFiniteNormaliserMoments) {
  ScratchDir dir;
  damaged_copy(dir, "norm.h5", poison("obs_norm_m2", "np.inf"));
  const auto r = run_uavmarl(
      "eval " + kTinyWorld + " --checkpoint norm.h5 --episodes 1 --out e.h5 --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("obs_norm_m2"), std::string::npos) << r.output;
}

// A finished result holds the whole checkpoint: renamed to RUN.ckpt it is resumable.
TEST(CheckpointDamage, ResumeRefusesANonFiniteOptimizerState) {
  ScratchDir dir;
  damaged_copy(dir, "adam.h5.ckpt", poison("exp_avg_sq/", "np.inf"));
  const auto r = run_uavmarl("train --resume adam.h5 --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("adam.h5.ckpt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exp_avg_sq"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("infinity"), std::string::npos) << r.output;
}

TEST(CheckpointDamage, ResumeCallsACutResultDamagedNotFinished) {
  ScratchDir dir;
  const std::string cut = dir.file("cut.h5");
  fs::copy_file(trained_file(), cut);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const auto r = run_uavmarl("train --resume cut.h5 --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cut.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("damaged"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("finished run"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace uavmarl
