#include "algorithms/register_builtin.h"

#include "algorithms/a2c/a2c.h"
#include "algorithms/ppo/ppo.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry) {
  register_ppo(registry);  // ppo, ppo-large
  register_a2c(registry);
}

}  // namespace uavmarl
