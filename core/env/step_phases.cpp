#include "core/env/step_phases.h"

namespace uavmarl {

const char* step_phase_name(StepPhase phase) {
  switch (phase) {
    case StepPhase::kPrepare:
      return "prepare";
    case StepPhase::kMove:
      return "move";
    case StepPhase::kDeadlines:
      return "deadlines";
    case StepPhase::kService:
      return "service";
    case StepPhase::kInventories:
      return "inventories";
    case StepPhase::kArrivals:
      return "arrivals";
    case StepPhase::kCommunication:
      return "communication";
    case StepPhase::kRewards:
      return "rewards";
    case StepPhase::kMetrics:
      return "metrics";
    case StepPhase::kObservations:
      return "observations";
    case StepPhase::kReset:
      return "reset";
    case StepPhase::kCount:
      break;
  }
  return "?";
}

}  // namespace uavmarl
