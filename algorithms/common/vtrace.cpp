#include "algorithms/common/vtrace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavmarl {

void compute_vtrace(const VtraceInputs& in, double gamma, std::span<float> vs,
                    std::span<float> pg_advantages) {
  const size_t n = in.rewards.size();
  if (in.behaviour_logp.size() != n || in.target_logp.size() != n || in.values.size() != n ||
      in.next_values.size() != n || in.terminated.size() != n || in.episode_end.size() != n ||
      vs.size() != n || pg_advantages.size() != n) {
    throw std::invalid_argument("compute_vtrace: all spans must have the same length");
  }
  double vs_minus_v_next = 0.0;  // (vs - V)_{t+1}
  for (size_t k = n; k-- > 0;) {
    if (in.episode_end[k]) vs_minus_v_next = 0.0;
    const double rho = std::exp(static_cast<double>(in.target_logp[k]) - in.behaviour_logp[k]);
    const double clipped = std::min(rho, 1.0);  // rho_bar_t = c_t = min(rho_t, 1)
    const double discount = in.terminated[k] ? 0.0 : gamma;
    const double value = in.values[k];
    const double next_value = in.next_values[k];
    const double vs_next = next_value + vs_minus_v_next;
    const double delta = clipped * (in.rewards[k] + discount * next_value - value);
    const double vs_minus_v = delta + discount * clipped * vs_minus_v_next;
    vs[k] = static_cast<float>(value + vs_minus_v);
    pg_advantages[k] = static_cast<float>(clipped * (in.rewards[k] + discount * vs_next - value));
    vs_minus_v_next = vs_minus_v;
  }
}

}  // namespace uavmarl
