// The one entry point a uavmarl plug-in exports. A plug-in is a shared library that
// links libuavmarl_core (and, for an algorithm built on uavmarl's learners or
// algorithms/common, libuavmarl_algorithms) and defines
//
//   UAVMARL_PLUGIN_ENTRY { if (host_api_version == kPluginApiVersion) {...register...}
//                          return kPluginApiVersion; }
//
// The host passes its API version; the plug-in registers only when they agree and always
// returns its own, so a stale plug-in is reported instead of crashing. Version 2:
// AlgorithmEntry gained key_section (core/algorithm.h). Version 3: AlgorithmEntry gained
// extra_threads and relative_cost, TrainContext threads (a sweep's thread budgets).
#pragma once

#include "core/registry.h"

namespace uavmarl {
inline constexpr int kPluginApiVersion = 3;
inline constexpr const char* kPluginEntrySymbol = "uavmarl_plugin_register";
}  // namespace uavmarl

extern "C" {
using uavmarl_plugin_register_fn = int (*)(uavmarl::Registry* registry, int host_api_version);
}

#define UAVMARL_PLUGIN_ENTRY                                                     \
  extern "C" __attribute__((visibility("default"))) int uavmarl_plugin_register( \
      uavmarl::Registry* registry, int host_api_version)
