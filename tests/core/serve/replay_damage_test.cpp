// `uavmarl serve --replay` on damaged or forged files: each of them exits 2 with a message
// that names the file and what is wrong, instead of "failed" (exit 1), an allocation
// failure, or the first line of another file. The copies are edited with h5py.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/core/serve/recorded_replay.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::run_uavmarl;
using test::ScratchDir;

// serve --replay FILE in DIR under a time limit: a file that is not refused would be
// served until killed (exit 124).
test::CommandResult replay(const std::string& file, const std::string& dir) {
  return test::run_shell("cd '" + dir + "' && timeout 30 '" + std::string(UAVMARL_BINARY) +
                         "' serve --replay " + file + " --port 0 2>&1");
}

using test::recorded_file;

struct Damage {
  const char* name;
  const char* python;  // run on the copy's h5py File f (numpy as np)
  const char* expected;
};

// A piece of Python that replaces the stored configuration's line OLD with NEW.
#define EDIT_CONFIG(OLD, NEW) "f.attrs['config'] = f.attrs['config'].replace('" OLD "', '" NEW "')"

const Damage kDamages[] = {
    {"Int64Positions",
     "p = f['eval/trajectories/1/positions'][...].astype('int64'); "
     "del f['eval/trajectories/1/positions']; f['eval/trajectories/1/positions'] = p",
     "positions"},
    {"NanPositions",
     "p = f['eval/trajectories/1/positions'][...].astype('float64'); p[0, 0, 0] = np.nan; "
     "del f['eval/trajectories/1/positions']; f['eval/trajectories/1/positions'] = p",
     "positions"},
    {"NoActions", "del f['eval/trajectories/1/actions']",
     "no dataset /eval/trajectories/1/actions"},
    {"NoPositions", "del f['eval/trajectories/0/positions']",
     "no dataset /eval/trajectories/0/positions"},
    {"NoFinalState", "del f['eval/trajectories/1/final_state']", "final_state/positions"},
    {"NoSeedColumn",
     "e = f['eval/episodes'][...]; import numpy.lib.recfunctions as r; "
     "e = r.drop_fields(e, 'seed'); del f['eval/episodes']; f['eval/episodes'] = e",
     "seed"},
    {"TrajectoryIsADataset",
     "del f['eval/trajectories/1']; f['eval/trajectories/1'] = np.arange(3)",
     "/eval/trajectories/1 is not a group"},
    {"ConfigIsNotText", "f.attrs['config'] = 5", "config"},
    {"NoPolicy", "del f['eval/summary'].attrs['policy']", "no attribute 'policy'"},
    {"ActionsOfAnotherType",
     "a = f['eval/trajectories/1/actions'][...].astype('float32'); "
     "del f['eval/trajectories/1/actions']; f['eval/trajectories/1/actions'] = a",
     "actions"},
    {"HugeFleet", EDIT_CONFIG("size = 4", "size = 1000000"), "for 1000000 UAVs"},
    {"LongerThanAnEpisode", EDIT_CONFIG("max_steps = 200", "max_steps = 100"), "at most 100 steps"},
    {"RowsNeverWritten",
     "t = f['eval/episodes'].dtype; del f['eval/episodes']; "
     "f.create_dataset('eval/episodes', shape=(10**7,), dtype=t, chunks=(4096,))",
     "/eval/episodes declares"},
    {"PositionsNeverWritten",
     "del f['eval/trajectories/1/positions']; "
     "f.create_dataset('eval/trajectories/1/positions', shape=(140, 4, 2), dtype='int16', "
     "chunks=(10, 4, 2), maxshape=(None, 4, 2)); "
     "f['eval/trajectories/1/positions'].resize((10**8, 4, 2))",
     "/eval/trajectories/1/positions declares"},
};

class ReplayDamage : public ::testing::TestWithParam<Damage> {};

TEST_P(ReplayDamage, ExitsTwoNamingTheFileAndTheProblem) {
  const Damage& d = GetParam();
  ScratchDir dir;
  const std::string copy = dir.file("damaged.h5");
  std::filesystem::copy_file(recorded_file(), copy);
  const auto py =
      test::run_shell("/usr/bin/python3 -c \"import h5py, numpy as np; f = h5py.File('" + copy +
                      "', 'r+'); " + d.python + "\" 2>&1");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  const auto r = replay("damaged.h5", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("damaged.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(d.expected), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("failed:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Replay, ReplayDamage, ::testing::ValuesIn(kDamages),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReplayDamage, ATruncatedFileExitsTwo) {
  ScratchDir dir;
  const std::string copy = dir.file("cut.h5");
  std::filesystem::copy_file(recorded_file(), copy);
  std::filesystem::resize_file(copy, std::filesystem::file_size(copy) * 3 / 4);
  const auto r = replay("cut.h5", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cut.h5"), std::string::npos) << r.output;
}

// A stored scenario.file is a path on the machine that wrote the result: what it holds
// there is never printed.
TEST(ReplayDamage, AStoredScenarioThatIsNoScenarioIsRefusedWithoutItsContent) {
  ScratchDir dir;
  const std::string secret = dir.write("secret.txt", "top-secret-line-1\nline 2\n");
  const std::string copy = dir.file("foreign.h5");
  std::filesystem::copy_file(recorded_file(), copy);
  const auto py = test::run_shell("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + copy +
                                  "', 'r+'); f.attrs['config'] = f.attrs['config'].replace("
                                  "'\\nfile =\\n', '\\nfile = " +
                                  secret + "\\n')\" 2>&1");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  const auto r = replay("foreign.h5", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("foreign.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("secret.txt' is not a valid scenario file"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("top-secret"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace uavmarl
