// The registry the tests act on: every built-in algorithm and the default plug-ins of the
// build (greedy, random), built once per test process.
#pragma once

#include "core/registry.h"

namespace uavmarl::test {

const Registry& builtin_registry();

}  // namespace uavmarl::test
