// Progress of long work (cli/README.md): on a terminal one line rewritten in place; otherwise
// (batch jobs, pipes) a plain log line at most every `log_every_s` seconds; nothing when
// quiet. Thread-safe: workers may report from any thread.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace uavmarl {

class ProgressReporter {
 public:
  ProgressReporter(std::FILE* stream, double log_every_s, bool quiet);
  ~ProgressReporter();  // ends an in-place line

  // `line` describes the current state; shown if due (or `force`).
  void report(const std::string& line, bool force = false);
  // Clears the in-place line so other output starts on a fresh line.
  void finish();
  bool on_terminal() const { return terminal_; }

  // "1:02:03", "4:05", "12s" for durations; "--" for an unknown one.
  static std::string format_duration(double seconds);

 private:
  std::FILE* stream_;
  double log_every_s_;
  bool quiet_;
  bool terminal_;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point last_;
  bool reported_once_ = false;
  std::mutex mutex_;
};

}  // namespace uavmarl
