// One environment step as a function of the simulator's plain state (core/env/step.cpp).
#pragma once

#include <cstdint>
#include <span>

#include "core/env/sim.h"
#include "core/env/step_phases.h"

namespace uavmarl {

// Applies ACTIONS (one per UAV) to W, writes each UAV's reward into REWARDS, and returns
// how the episode stands; TIMER (may be null) gets each phase's wall time. The caller
// checks the sizes and that the episode has not ended.
StepResult step_sim(Sim& sim, std::span<const int8_t> actions, std::span<float> rewards,
                    StepPhaseTimer* timer);

}  // namespace uavmarl
