// Where an environment step's time goes, for `uavmarl bench env`: an Env given a
// StepPhaseTimer (Env::set_phase_timer) reads the clock after each phase of step()
// (core/env/RULES.md section 4's order), of reset() and of writing observations, and adds
// each interval to its phase. Off (a null timer) it costs one branch per phase.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>

namespace uavmarl {

enum class StepPhase : uint8_t {
  kPrepare,        // reward buffers cleared, pending tasks counted, potentials
  kMove,           // 2: moves, batteries, conflicts
  kDeadlines,      // 4: deadlines checked
  kService,        // 3: pickups, deliveries, refills
  kInventories,    // 5: clinic consumption and restock requests
  kArrivals,       // 6: new tasks
  kCommunication,  // 7: sightings and relays
  kRewards,        // 8: pending counted again, the end checked, distance shaping
  kMetrics,        // the step's metrics and rewards handed out
  kObservations,   // every UAV's observation written
  kReset,          // a new episode started
  kCount
};
inline constexpr int kStepPhaseCount = static_cast<int>(StepPhase::kCount);

const char* step_phase_name(StepPhase phase);

class StepPhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;
  void start() { last_ = Clock::now(); }
  // Adds the time since the last start() or lap() to PHASE.
  void lap(StepPhase phase) {
    const auto now = Clock::now();
    seconds_[static_cast<int>(phase)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  double seconds(StepPhase phase) const { return seconds_[static_cast<int>(phase)]; }
  void clear() { seconds_.fill(0.0); }

 private:
  Clock::time_point last_{};
  std::array<double, kStepPhaseCount> seconds_{};
};

}  // namespace uavmarl
