// The episodes a learning-curve row summarises. RLlib smooths episode statistics over the
// last 100 episodes (metrics_num_episodes_for_smoothing), so a row is defined even in an
// iteration where no episode ended. The window is part of a checkpoint: a resumed run
// must write the same rows as an uninterrupted one.
//
// Each episode is kept as the values of fields(): return, success, length,
// mission time, deliveries, and the return split by reward row.
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "core/env/episode_metrics.h"
#include "core/io/location.h"

namespace uavmarl {

class EpisodeWindow {
 public:
  static constexpr std::size_t kCapacity = 100;

  // "episode_return", "success", "steps", "mission_time_s", "delivered", then
  // "reward_<row>" for every reward row, in RewardRow order.
  static const std::vector<std::string>& fields();

  void add(const std::vector<EpisodeMetrics>& finished);
  std::size_t size() const { return episodes_.size(); }

  // NaN while the window is empty.
  double mean(std::size_t field) const;
  double return_mean() const { return mean(kReturn); }
  double return_min() const;
  double return_max() const;
  double length_mean() const { return mean(kSteps); }
  double success_rate() const { return mean(kSuccess); }
  double mission_time_s_mean() const { return mean(kMissionTime); }
  double delivered_mean() const { return mean(kDelivered); }
  double reward_row_mean(int row) const { return mean(kFirstRewardRow + row); }

  // As one float64 array per field, oldest first.
  void save(h5::Location group) const;
  void load(h5::Location group);

 private:
  enum : std::size_t { kReturn, kSuccess, kSteps, kMissionTime, kDelivered, kFirstRewardRow };
  using Entry = std::vector<double>;  // one value per field

  std::deque<Entry> episodes_;
};

}  // namespace uavmarl
