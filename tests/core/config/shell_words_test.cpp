#include "core/config/shell_words.h"

#include <gtest/gtest.h>

namespace uavmarl::config {
namespace {

TEST(ShellWords, QuotesOnlyWhatTheShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_quote("--fleet.size=8"), "--fleet.size=8");
  EXPECT_EQ(shell_quote("results/x-1.h5"), "results/x-1.h5");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("my dir"), "'my dir'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(join_shell_words({"uavmarl", "train", "--out", "a b.h5", "--seed", "3"}),
            "uavmarl train --out 'a b.h5' --seed 3");
}

}  // namespace
}  // namespace uavmarl::config
