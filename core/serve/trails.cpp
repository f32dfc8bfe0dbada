#include "core/serve/trails.h"

namespace uavmarl {

Trails::Trails(int fleet_size, int length) : length_(length + 1), trails_(fleet_size) {
  for (auto& trail : trails_) trail.reserve(static_cast<size_t>(length_));
}

void Trails::restart(const Env& env) {
  for (auto& trail : trails_) trail.clear();
  record(env);
}

void Trails::record(const Env& env) {
  for (size_t i = 0; i < trails_.size(); ++i) {
    auto& trail = trails_[i];
    if (static_cast<int>(trail.size()) == length_) trail.erase(trail.begin());
    trail.push_back(env.uavs()[i].cell);
  }
}

}  // namespace uavmarl
