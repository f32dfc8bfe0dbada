// The algorithms built into the executable, registered explicitly from one function that
// main and the tests call (no static constructors).
#pragma once

#include "core/registry.h"

namespace uavmarl {

void register_builtin_algorithms(Registry& registry);

}  // namespace uavmarl
