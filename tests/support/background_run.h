// The real `uavmarl` binary started in the background, so a test can signal it at a
// chosen moment (SIGINT, SIGTERM, SIGKILL) the way a user or a batch scheduler would.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>

namespace uavmarl::test {

class BackgroundRun {
 public:
  // `arguments` as shell words; output goes to DIRECTORY/background.log.
  BackgroundRun(const std::string& arguments, const std::string& directory);
  ~BackgroundRun();  // kills the process if it is still running
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  // Polls READY every few milliseconds; false if the process ended or TIMEOUT passed first.
  bool wait_until(const std::function<bool()>& ready, std::chrono::seconds timeout);
  // Sends SIGNAL and waits for the exit; returns the exit code (128 + signal if killed).
  int signal_and_wait(int signal);
  int wait();

 private:
  pid_t pid_ = -1;
};

}  // namespace uavmarl::test
