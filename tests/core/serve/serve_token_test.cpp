// The token's sources and the warning for a server others can reach
// (core/serve/serve_token.h).
#include "core/serve/serve_token.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl {
namespace {

TEST(ServeToken, OneSourceAtMostAndNeverEmpty) {
  EXPECT_EQ(serve_token({}), "");
  EXPECT_EQ(serve_token({.option = "abc"}), "abc");
  EXPECT_EQ(serve_token({.environment = "xyz"}), "xyz");
  EXPECT_THROW(serve_token({.option = ""}), UsageError);
  EXPECT_THROW(serve_token({.environment = ""}), UsageError);
  EXPECT_THROW(serve_token({.option = "a b"}), UsageError);
  EXPECT_THROW(serve_token({.option = "a", .environment = "b"}), UsageError);
  test::ScratchDir dir;
  EXPECT_EQ(serve_token({.file = dir.write("t", "  s3cret\r\n")}), "s3cret");
  EXPECT_THROW(serve_token({.file = dir.write("e", "\n")}), UsageError);
  EXPECT_THROW(serve_token({.file = dir.file("missing")}), UsageError);
}

TEST(ServeToken, WarnsBeyondLoopbackWithoutAToken) {
  EXPECT_FALSE(exposure_warning("127.0.0.1", false));
  EXPECT_FALSE(exposure_warning("::1", false));
  EXPECT_FALSE(exposure_warning("0.0.0.0", true));
  for (const char* address : {"0.0.0.0", "::", "192.168.1.5"}) {
    const auto warning = exposure_warning(address, false);
    ASSERT_TRUE(warning) << address;
    EXPECT_NE(warning->find("WARNING"), std::string::npos);
    EXPECT_NE(warning->find(address), std::string::npos);
  }
}

}  // namespace
}  // namespace uavmarl
