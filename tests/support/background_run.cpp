#include "tests/support/background_run.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <thread>

namespace uavmarl::test {

BackgroundRun::BackgroundRun(const std::string& arguments, const std::string& directory) {
  const std::string command = "cd '" + directory + "' && exec '" + std::string(UAVMARL_BINARY) +
                              "' " + arguments + " > background.log 2>&1";
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
}

BackgroundRun::~BackgroundRun() {
  if (pid_ > 0) signal_and_wait(SIGKILL);
}

bool BackgroundRun::wait_until(const std::function<bool()>& ready, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int BackgroundRun::signal_and_wait(int signal) {
  if (pid_ <= 0) return -1;
  kill(pid_, signal);
  return wait();
}

int BackgroundRun::wait() {
  if (pid_ <= 0) return -1;
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace uavmarl::test
