// The recent cells of every UAV, for the page's trails: a bounded window per UAV, sized
// once, so recording a step never allocates.
#pragma once

#include <span>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {

class Trails {
 public:
  Trails(int fleet_size, int length);
  // Forgets everything and starts every trail at the UAVs' current cells.
  void restart(const Env& env);
  // Appends the UAVs' current cells, dropping the oldest beyond the length.
  void record(const Env& env);
  std::span<const std::vector<Cell>> view() const { return trails_; }

 private:
  int length_ = 0;
  std::vector<std::vector<Cell>> trails_;
};

}  // namespace uavmarl
