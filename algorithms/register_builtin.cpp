#include "algorithms/register_builtin.h"

#include "algorithms/a2c/a2c.h"
#include "algorithms/appo/appo.h"
#include "algorithms/impala/impala.h"
#include "algorithms/mappo/mappo.h"
#include "algorithms/ppo/ppo.h"
#include "algorithms/ppo_lstm/ppo_lstm.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry) {
  register_ppo(registry);  // ppo, ppo-large
  register_ppo_lstm(registry);
  register_mappo(registry);
  register_a2c(registry);
  register_impala(registry);
  register_appo(registry);
}

}  // namespace uavmarl
