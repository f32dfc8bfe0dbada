#include "core/train/episode_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/array.h"

namespace uavmarl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kFields[] = {"episode_return", "success", "steps", "mission_time_s"};

}  // namespace

void EpisodeWindow::add(const std::vector<EpisodeMetrics>& finished) {
  for (const EpisodeMetrics& m : finished) {
    episodes_.push_back(
        {m.episode_return, m.success ? 1.0 : 0.0, static_cast<double>(m.steps), m.mission_time_s});
    if (episodes_.size() > kCapacity) episodes_.pop_front();
  }
}

template <class Field>
double EpisodeWindow::mean(Field field) const {
  if (episodes_.empty()) return kNaN;
  double sum = 0;
  for (const Entry& e : episodes_) sum += field(e);
  return sum / static_cast<double>(episodes_.size());
}

double EpisodeWindow::return_mean() const {
  return mean([](const Entry& e) { return e.episode_return; });
}
double EpisodeWindow::length_mean() const {
  return mean([](const Entry& e) { return e.steps; });
}
double EpisodeWindow::success_rate() const {
  return mean([](const Entry& e) { return e.success; });
}
double EpisodeWindow::mission_time_s_mean() const {
  return mean([](const Entry& e) { return e.mission_time_s; });
}

double EpisodeWindow::return_min() const {
  if (episodes_.empty()) return kNaN;
  return std::min_element(episodes_.begin(), episodes_.end(),
                          [](auto& a, auto& b) { return a.episode_return < b.episode_return; })
      ->episode_return;
}

double EpisodeWindow::return_max() const {
  if (episodes_.empty()) return kNaN;
  return std::max_element(episodes_.begin(), episodes_.end(),
                          [](auto& a, auto& b) { return a.episode_return < b.episode_return; })
      ->episode_return;
}

void EpisodeWindow::save(h5::Location group) const {
  std::vector<double> column(episodes_.size());
  double Entry::*members[] = {&Entry::episode_return, &Entry::success, &Entry::steps,
                              &Entry::mission_time_s};
  for (int f = 0; f < 4; ++f) {
    std::transform(episodes_.begin(), episodes_.end(), column.begin(),
                   [&](const Entry& e) { return e.*members[f]; });
    h5::write_array<double>(group, kFields[f], column.data(), {column.size()});
  }
}

void EpisodeWindow::load(h5::Location group) {
  std::vector<std::vector<double>> columns;
  for (const char* field : kFields) columns.push_back(h5::read_array<double>(group, field).data);
  const std::size_t n = columns[0].size();
  for (const auto& c : columns) {
    if (c.size() != n || n > kCapacity) {
      throw RunError("checkpoint: the episode window's arrays disagree in length");
    }
  }
  episodes_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    episodes_.push_back({columns[0][i], columns[1][i], columns[2][i], columns[3][i]});
  }
}

}  // namespace uavmarl
