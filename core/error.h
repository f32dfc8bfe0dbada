// The two kinds of failure a user can see, mapped to exit codes once, in cli/dispatch.cpp:
// UsageError -> 2 (bad option, key, value or input file; the message names it and says
// what is allowed), RunError -> 1 (the run itself failed).
#pragma once

#include <stdexcept>
#include <string>

namespace uavmarl {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInterrupted = 130;

}  // namespace uavmarl
