#include "algorithms/register_builtin.h"

#include "algorithms/ppo/ppo.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry) { register_ppo(registry); }

}  // namespace uavmarl
