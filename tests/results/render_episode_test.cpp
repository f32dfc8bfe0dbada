// results/render_episode.py end to end: on an evaluation recorded by the real binary
// (greedy on the built-in Brussels scenario, short episodes) it writes a GIF with one frame
// per recorded state (the reset, every --every-th step, the final state) and an MP4 with
// the same frames, and its mission time agrees with the file's; a missing, non-HDF5 or
// unrecorded file, an episode that was not recorded, a bad option, an unwritable output and
// an .mp4 without ffmpeg exit 2 with a message that names them, and leave no output behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "core/io/file.h"
#include "core/io/table_io.h"
#include "tests/support/programs.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::ScratchDir;

CommandResult run_render(const std::string& arguments, const std::string& directory,
                         const std::string& environment = "") {
  return test::run_results_script("render_episode.py", arguments, directory, environment);
}

// Frames of the GIF or MP4 at PATH, counted by Pillow or ffprobe; -1 if unreadable.
long frame_count(const std::string& path) {
  const std::string count =
      path.ends_with(".gif") ? "/usr/bin/python3 -c \"from PIL import Image; print(Image.open('" +
                                   path + "').n_frames)\""
                             : test::program("ffprobe") +
                                   " -v error -count_frames -select_streams v:0 -show_entries "
                                   "stream=nb_read_frames -of csv=p=0 '" +
                                   path + "'";
  const auto r = test::run_shell(count + " 2>&1");
  if (r.exit_code != 0) return -1;
  char* end = nullptr;
  const long frames = std::strtol(r.output.c_str(), &end, 10);
  return end != r.output.c_str() ? frames : -1;
}

// The frames drawn for an episode of STEPS steps: states 0, EVERY, 2 EVERY ... and STEPS.
long expected_frames(int64_t steps, int64_t every) {
  return static_cast<long>(steps / every + 1 + (steps % every != 0 ? 1 : 0));
}

class RenderEpisode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<ScratchDir>();
    const auto r = test::run_uavmarl(
        "eval --policy greedy --episodes 2 --record 2 --mission.max_steps 24 --seed 3 --quiet "
        "--out greedy.h5",
        dir_->path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto file = h5::File::open_read_only(dir_->file("greedy.h5"));
    steps_ = h5::read_column<int64_t>(file, "eval/episodes", "steps");
    mission_time_s_ = h5::read_column<double>(file, "eval/episodes", "mission_time_s");
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<ScratchDir> dir_;
  static std::vector<int64_t> steps_;
  static std::vector<double> mission_time_s_;
};

std::unique_ptr<ScratchDir> RenderEpisode::dir_;
std::vector<int64_t> RenderEpisode::steps_;
std::vector<double> RenderEpisode::mission_time_s_;

TEST_F(RenderEpisode, WritesAGifWithAFramePerStateAndTheFilesMissionTime) {
  ASSERT_EQ(steps_.size(), 2u);
  const auto r = run_render("greedy.h5 --episode 1 --out figures/e1.gif --dpi 40", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string gif = dir_->file("figures/e1.gif");
  EXPECT_EQ(frame_count(gif), expected_frames(steps_[1], 1)) << r.output;
  EXPECT_NE(r.output.find("wrote figures/e1.gif"), std::string::npos) << r.output;
  // The mission time of the last frame, summed from the steps, is the evaluation's.
  char expected[64];
  std::snprintf(expected, sizeof expected, "mission time %.1f s", mission_time_s_[1]);
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output << " expected " << expected;
  for (const auto& entry : fs::directory_iterator(dir_->file("figures"))) {
    EXPECT_EQ(entry.path().filename().string().find("partial"), std::string::npos) << entry.path();
  }
}

TEST_F(RenderEpisode, EveryNthStepAndAlwaysTheFinalState) {
  const auto r = run_render("greedy.h5 --every 5 --out every5.gif --dpi 40", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(frame_count(dir_->file("every5.gif")), expected_frames(steps_[0], 5)) << r.output;
}

TEST_F(RenderEpisode, DefaultsToEpisodeZeroBesideTheFile) {
  const auto r = run_render("'" + dir_->file("greedy.h5") + "' --dpi 40 --every 6", ".");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(frame_count(dir_->file("greedy-episode0.gif")), expected_frames(steps_[0], 6));
}

TEST_F(RenderEpisode, WritesAnMp4WithFfmpeg) {
  UAVMARL_REQUIRE_TOOLS({"ffmpeg", "ffprobe"});
  // 75 dpi makes 787.5 x 525 pixels: odd sizes, which the encoder cannot take as they are.
  const auto r = run_render("greedy.h5 --out e0.mp4 --dpi 75 --fps 10", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string mp4 = dir_->file("e0.mp4");
  ASSERT_TRUE(fs::exists(mp4)) << r.output;
  EXPECT_GT(fs::file_size(mp4), 1000u);
  EXPECT_EQ(frame_count(mp4), expected_frames(steps_[0], 1));
}

TEST_F(RenderEpisode, RefusesAnEpisodeThatWasNotRecordedListingTheRecordedOnes) {
  const auto r = run_render("greedy.h5 --episode 2 --out e2.gif", dir_->path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("episode 2 was not recorded"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("one of 0, 1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_->file("e2.gif")));
}

TEST_F(RenderEpisode, RefusesBadOptions) {
  const std::pair<std::string, std::string> cases[] = {
      {"--out bad.png", ".gif or .mp4"},           {"--fps 0 --out bad.gif", "--fps"},
      {"--every zero --out bad.gif", "--every"},   {"--dpi 5 --out bad.gif", "--dpi"},
      {"--episode -1 --out bad.gif", "--episode"}, {"--out greedy.h5/bad.gif", "cannot write it"},
  };
  for (const auto& [options, expected] : cases) {
    const auto r = run_render("greedy.h5 " + options, dir_->path());
    EXPECT_EQ(r.exit_code, 2) << options << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << options << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_->file("bad.png")));
  EXPECT_FALSE(fs::exists(dir_->file("bad.gif")));
}

TEST_F(RenderEpisode, RefusesAnMp4WithoutFfmpegOnPath) {
  const auto r =
      run_render("greedy.h5 --out e0-noffmpeg.mp4", dir_->path(), "PATH=/nonexistent-uavmarl-test");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("needs ffmpeg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_->file("e0-noffmpeg.mp4")));
}

TEST(RenderEpisodeRefuses, AMissingFile) {
  const ScratchDir dir;
  const auto r = run_render("none.h5 --out x.gif", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("none.h5: no such file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("x.gif")));
}

TEST(RenderEpisodeRefuses, AFileThatIsNotHdf5) {
  const ScratchDir dir;
  dir.write("bad.h5", "not HDF5");
  const auto r = run_render("bad.h5 --out x.gif", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.h5: unreadable as HDF5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("x.gif")));
}

TEST(RenderEpisodeRefuses, AnEvaluationWithoutRecordings) {
  const ScratchDir dir;
  const auto made = test::run_uavmarl(
      "eval --policy greedy --episodes 1 --mission.max_steps 5 --quiet --out plain.h5", dir.path());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto r = run_render("plain.h5 --out x.gif", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plain.h5: no recorded episodes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--record"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("x.gif")));
}

}  // namespace
}  // namespace uavmarl
