// V-trace (Espeholt et al. 2018), as algorithms/README.md gives it for IMPALA and APPO, with
// rho_bar = pg_rho_bar = c_bar = 1 and no lambda. For one agent's fragment in time order:
//   rho_t = exp(logpi_t - logmu_t);  rho_bar_t = c_t = min(rho_t, 1)
//   g_t = gamma * (1 - terminated_t)
//   delta_t = rho_bar_t (r_t + g_t V_{t+1} - V_t)
//   (vs - V)_t = delta_t + g_t c_t (vs - V)_{t+1}        from 0, backwards
//   pg_adv_t = min(rho_t, 1) (r_t + g_t vs_{t+1} - V_t)
// V_{t+1} is next_values[t]: the value of the state after step t, the fragment's bootstrap
// at its end, and the final observation's value where an episode was truncated inside the
// fragment. At every episode end the recursion restarts ((vs - V)_{t+1} = 0, so
// vs_{t+1} = V_{t+1}), so nothing leaks from the next episode into this one.
#pragma once

#include <cstdint>
#include <span>

namespace uavmarl {

struct VtraceInputs {
  std::span<const float> behaviour_logp;  // log mu(a_t | s_t), from the actor that sampled
  std::span<const float> target_logp;     // log pi(a_t | s_t), the learner's policy
  std::span<const float> rewards;
  std::span<const float> values;       // V(s_t)
  std::span<const float> next_values;  // V(s_{t+1}) as above
  std::span<const uint8_t> terminated;
  std::span<const uint8_t> episode_end;  // terminated or truncated
};

void compute_vtrace(const VtraceInputs& in, double gamma, std::span<float> vs,
                    std::span<float> pg_advantages);

}  // namespace uavmarl
