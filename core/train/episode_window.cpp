#include "core/train/episode_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/array.h"

namespace uavmarl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> make_fields() {
  std::vector<std::string> fields = {"episode_return", "success", "steps", "mission_time_s",
                                     "delivered"};
  for (const auto name : kRewardRowNames) fields.push_back("reward_" + std::string(name));
  return fields;
}

}  // namespace

const std::vector<std::string>& EpisodeWindow::fields() {
  static const std::vector<std::string> names = make_fields();
  return names;
}

void EpisodeWindow::add(const std::vector<EpisodeMetrics>& finished) {
  for (const EpisodeMetrics& m : finished) {
    Entry entry = {m.episode_return, m.success ? 1.0 : 0.0, static_cast<double>(m.steps),
                   m.mission_time_s, static_cast<double>(m.delivered)};
    entry.insert(entry.end(), m.reward_by_row.begin(), m.reward_by_row.end());
    episodes_.push_back(std::move(entry));
    if (episodes_.size() > kCapacity) episodes_.pop_front();
  }
}

double EpisodeWindow::mean(std::size_t field) const {
  if (episodes_.empty()) return kNaN;
  double sum = 0;
  for (const Entry& e : episodes_) sum += e[field];
  return sum / static_cast<double>(episodes_.size());
}

double EpisodeWindow::return_min() const {
  if (episodes_.empty()) return kNaN;
  double low = episodes_.front()[kReturn];
  for (const Entry& e : episodes_) low = std::min(low, e[kReturn]);
  return low;
}

double EpisodeWindow::return_max() const {
  if (episodes_.empty()) return kNaN;
  double high = episodes_.front()[kReturn];
  for (const Entry& e : episodes_) high = std::max(high, e[kReturn]);
  return high;
}

void EpisodeWindow::save(h5::Location group) const {
  std::vector<double> column(episodes_.size());
  for (std::size_t f = 0; f < fields().size(); ++f) {
    std::transform(episodes_.begin(), episodes_.end(), column.begin(),
                   [&](const Entry& e) { return e[f]; });
    h5::write_array<double>(group, fields()[f], column.data(), {column.size()});
  }
}

void EpisodeWindow::load(h5::Location group) {
  std::vector<std::vector<double>> columns;
  for (const auto& field : fields()) columns.push_back(h5::read_array<double>(group, field).data);
  const std::size_t n = columns[0].size();
  for (const auto& c : columns) {
    if (c.size() != n || n > kCapacity) {
      throw RunError("checkpoint: the episode window's arrays disagree in length");
    }
  }
  episodes_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    Entry entry(fields().size());
    for (std::size_t f = 0; f < fields().size(); ++f) entry[f] = columns[f][i];
    episodes_.push_back(std::move(entry));
  }
}

}  // namespace uavmarl
