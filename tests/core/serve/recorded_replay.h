// The recording the replay tests serve and damage: one evaluation with two recorded greedy
// episodes (4 UAVs, seed 5), written once for the test process.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_command.h"

namespace uavmarl::test {

inline const std::string& recorded_file() {
  static ScratchDir* dir = new ScratchDir;
  static const std::string path = [] {
    const auto r = run_uavmarl(
        "eval --policy greedy --episodes 3 --record 2 --fleet 4 --seed 5 --out rec.h5 --quiet",
        dir->path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir->file("rec.h5");
  }();
  return path;
}

}  // namespace uavmarl::test
