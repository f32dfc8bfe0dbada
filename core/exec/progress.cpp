#include "core/exec/progress.h"

#include <unistd.h>

#include <cmath>

namespace uavmarl {
namespace {
constexpr double kTerminalRefreshS = 0.2;  // fast enough to look live, cheap to print
}

ProgressReporter::ProgressReporter(std::FILE* stream, double log_every_s, bool quiet)
    : stream_(stream),
      log_every_s_(log_every_s),
      quiet_(quiet),
      terminal_(isatty(fileno(stream)) != 0),
      last_(std::chrono::steady_clock::now()) {}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::report(const std::string& line, bool force) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const double interval = terminal_ ? kTerminalRefreshS : log_every_s_;
  if (!force && reported_once_ && since < interval) return;
  if (!force && !reported_once_ && !terminal_ && since < interval) return;
  last_ = now;
  reported_once_ = true;
  if (terminal_) {
    std::fprintf(stream_, "\r\033[K%s", line.c_str());
    line_open_ = true;
  } else {
    std::fprintf(stream_, "%s\n", line.c_str());
  }
  std::fflush(stream_);
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  if (line_open_) {
    std::fprintf(stream_, "\r\033[K");
    std::fflush(stream_);
    line_open_ = false;
  }
}

std::string ProgressReporter::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const long total = std::lround(seconds);
  const long h = total / 3600, m = (total % 3600) / 60, s = total % 60;
  char text[32];
  if (h > 0) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", h, m, s);
  } else if (m > 0) {
    std::snprintf(text, sizeof text, "%ld:%02ld", m, s);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

}  // namespace uavmarl
