#include "algorithms/register_builtin.h"

#include "algorithms/appo/appo.h"
#include "algorithms/impala/impala.h"
#include "algorithms/ppo/ppo.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry) {
  register_ppo(registry);
  register_impala(registry);
  register_appo(registry);
}

}  // namespace uavmarl
