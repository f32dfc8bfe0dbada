#include "algorithms/register_builtin.h"

#include "algorithms/ppo/ppo.h"
#include "algorithms/ppo_lstm/ppo_lstm.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry) {
  register_ppo(registry);
  register_ppo_lstm(registry);
}

}  // namespace uavmarl
