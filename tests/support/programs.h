// The programs the tests run besides uavmarl, each found by tests/CMakeLists.txt
// (UAVMARL_TEST_PROGRAMS) in Debian's system folders. Going through this list keeps every
// program a test runs visible to the set-up check (tests/setup/setup_packages_test.py),
// which maps each found path to the package that must bring it.
#pragma once

#include <optional>
#include <string>

namespace uavmarl::test {

// The absolute path of PROGRAM as configure found it, or "" where it is not installed.
// A name missing from UAVMARL_TEST_PROGRAMS is a mistake in the test: it fails the test.
std::string program(const std::string& name);

// Why a test cannot run here ("osmium is not installed"), or nothing when it can: each
// program in NAMES is installed and /usr/bin/python3 imports each of MODULES.
std::optional<std::string> missing_tools(std::initializer_list<const char*> programs,
                                         std::initializer_list<const char*> modules = {});

// Whether a missing tool fails a test instead of skipping it: UAVMARL_REQUIRE_TOOLS=1, as CI
// sets, so that a test that cannot run on a freshly set-up machine shows there.
bool tools_required();

}  // namespace uavmarl::test

// Skips the test (fails it under UAVMARL_REQUIRE_TOOLS=1) unless the tools are here.
#define UAVMARL_REQUIRE_TOOLS(...)                                        \
  do {                                                                    \
    if (const auto why = ::uavmarl::test::missing_tools(__VA_ARGS__)) {   \
      if (::uavmarl::test::tools_required()) FAIL() << *why;              \
      GTEST_SKIP() << *why << " (UAVMARL_REQUIRE_TOOLS=1 fails instead)"; \
    }                                                                     \
  } while (false)
