// The learner's weights as actors receive them (algorithms/README.md, "Asynchrony";
// RLlib's broadcast_interval): the learner publishes a snapshot of its policy tensors with
// a version number, each actor copies the newest snapshot into its own network before a
// fragment when its copy is older. Both copies happen under one lock into buffers sized at
// construction, so neither side allocates and an actor never reads half-written weights.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "core/nn/parameter_set.h"

namespace uavmarl {

// Copies every tensor of TO from the tensor of FROM with the same name (FROM may hold
// more, e.g. a critic); throws std::invalid_argument when one is missing or shaped
// differently. For target networks and actors' copies of a learner's policy.
void copy_values_by_name(const nn::ParameterSet<float>& from, nn::ParameterSet<float>& to);

class WeightBroadcast {
 public:
  // Snapshots the tensors of LEARNER whose names start with PREFIX, published as
  // version 0.
  WeightBroadcast(const nn::ParameterSet<float>& learner, const std::string& prefix);

  // Copies those tensors from LEARNER (the set given at construction) as VERSION.
  void publish(int64_t version);
  int64_t version() const;

  // What an actor holds: which publication (serial, -1 for none) and its version. A
  // publication is new by serial, so a learner that loads an older checkpoint still
  // reaches its actors.
  struct Held {
    int64_t serial = -1;
    int64_t version = 0;
  };
  // When a newer publication than HELD exists, copies it into ACTOR (which holds tensors
  // of the same names and shapes) and updates HELD.
  void fetch(Held& held, nn::ParameterSet<float>& actor) const;

 private:
  struct Slot {
    const nn::Parameter<float>* source;
    nn::Matrix<float> value;
  };
  std::vector<Slot> slots_;
  mutable std::mutex mutex_;
  std::atomic<int64_t> serial_{0};
  int64_t version_ = 0;  // guarded by mutex_
};

}  // namespace uavmarl
