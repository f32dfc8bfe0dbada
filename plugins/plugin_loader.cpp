#include "plugins/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "plugins/plugin_api.h"

namespace uavmarl {
namespace fs = std::filesystem;

void load_plugin(Registry& registry, const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UsageError("--plugin: '" + path + "' does not exist");
  if (!fs::is_regular_file(path, ec)) throw UsageError("--plugin: '" + path + "' is not a file");
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw UsageError("--plugin: cannot load '" + path +
                     "' as a shared library: " + (why ? why : "unknown error"));
  }
  dlerror();
  auto* entry = reinterpret_cast<uavmarl_plugin_register_fn>(dlsym(handle, kPluginEntrySymbol));
  if (entry == nullptr) {
    dlclose(handle);
    throw UsageError("--plugin: '" + path + "' has no entry point '" + kPluginEntrySymbol +
                     "' (declare it with UAVMARL_PLUGIN_ENTRY from plugins/plugin_api.h)");
  }
  registry.set_current_origin(path);
  int plugin_version = 0;
  try {
    plugin_version = entry(&registry, kPluginApiVersion);
  } catch (...) {
    registry.set_current_origin("built-in");
    throw;
  }
  registry.set_current_origin("built-in");
  if (plugin_version != kPluginApiVersion) {
    throw UsageError("--plugin: '" + path + "' was built for plug-in API version " +
                     std::to_string(plugin_version) + "; this uavmarl has version " +
                     std::to_string(kPluginApiVersion) + " (rebuild the plug-in)");
  }
  registry.note_plugin(path);
}

void load_plugins_from(Registry& registry, const std::string& directory) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return;
  std::vector<std::string> paths;
  for (const auto& item : fs::directory_iterator(directory, ec)) {
    const std::string name = item.path().filename().string();
    if (name.starts_with("libuavmarl_") && name.ends_with(".so")) paths.push_back(item.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const auto& path : paths) load_plugin(registry, path);
}

std::string default_plugin_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "plugins";
  const fs::path beside = exe.parent_path() / "plugins";
  if (fs::is_directory(beside, ec)) return beside.string();
  return (exe.parent_path().parent_path() / "lib" / "uavmarl" / "plugins").string();
}

}  // namespace uavmarl
