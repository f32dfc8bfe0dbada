// The rows of the reward table (core/env/RULES.md section 5, and the potential-based
// shaping of section 5a), so that a return can be split into what paid for it: every
// reward the simulator pays goes through one row, and the rows add up to the return.
#pragma once

#include <array>
#include <string_view>

namespace uavmarl {

enum class RewardRow : int {
  kDelivery = 0,
  kBonus,  // critical / urgent delivery bonus, on time only
  kEarly,
  kViolation,
  kMortality,
  kProximity,
  kPickup,
  kClaim,
  kDistanceReduction,
  kProgress,
  kRefill,
  kDepotVisit,
  kMoveCost,
  kIdle,
  kShaping,  // gamma Phi(s') - Phi(s), reward.shaping = potential only
};
inline constexpr int kRewardRowCount = 15;

// snake_case names, as the columns reward_<name> of the result files.
inline constexpr std::array<std::string_view, kRewardRowCount> kRewardRowNames = {
    "delivery",           "bonus",     "early",  "violation",
    "mortality",          "proximity", "pickup", "claim",
    "distance_reduction", "progress",  "refill", "depot_visit",
    "move_cost",          "idle",      "shaping"};

inline constexpr int row_index(RewardRow row) { return static_cast<int>(row); }
static_assert(row_index(RewardRow::kShaping) + 1 == kRewardRowCount);

}  // namespace uavmarl
