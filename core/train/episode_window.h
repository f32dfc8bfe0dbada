// The episodes a learning-curve row summarises. RLlib smooths episode statistics over the
// last 100 episodes (metrics_num_episodes_for_smoothing), so a row is defined even in an
// iteration where no episode ended. The window is part of a checkpoint: a resumed run
// must write the same rows as an uninterrupted one.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "core/env/episode_metrics.h"
#include "core/io/location.h"

namespace uavmarl {

class EpisodeWindow {
 public:
  static constexpr std::size_t kCapacity = 100;

  void add(const std::vector<EpisodeMetrics>& finished);
  std::size_t size() const { return episodes_.size(); }

  // NaN while the window is empty.
  double return_mean() const;
  double return_min() const;
  double return_max() const;
  double length_mean() const;
  double success_rate() const;
  double mission_time_s_mean() const;

  // As four float64 arrays (return, success, steps, mission_time_s), oldest first.
  void save(h5::Location group) const;
  void load(h5::Location group);

 private:
  struct Entry {
    double episode_return = 0;
    double success = 0;
    double steps = 0;
    double mission_time_s = 0;
  };
  template <class Field>
  double mean(Field field) const;

  std::deque<Entry> episodes_;
};

}  // namespace uavmarl
