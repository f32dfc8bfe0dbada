// The one entry point a uavmarl plug-in exports. A plug-in is a shared library that
// links libuavmarl_core and defines
//
//   UAVMARL_PLUGIN_ENTRY { if (host_api_version == kPluginApiVersion) {...register...}
//                          return kPluginApiVersion; }
//
// The host passes its API version; the plug-in registers only when they agree and always
// returns its own, so a stale plug-in is reported instead of crashing.
#pragma once

#include "core/registry.h"

namespace uavmarl {
inline constexpr int kPluginApiVersion = 1;
inline constexpr const char* kPluginEntrySymbol = "uavmarl_plugin_register";
}  // namespace uavmarl

extern "C" {
using uavmarl_plugin_register_fn = int (*)(uavmarl::Registry* registry, int host_api_version);
}

#define UAVMARL_PLUGIN_ENTRY                                                     \
  extern "C" __attribute__((visibility("default"))) int uavmarl_plugin_register( \
      uavmarl::Registry* registry, int host_api_version)
