#include "furrow/graph/plugin.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace furrow::graph {

LoadedPlugin loadPlugin(const std::filesystem::path& file, Registry& registry) {
  const std::string where = "plugin '" + file.string() + "'";
  if (!std::filesystem::exists(file)) throw PluginError(where + ": no such file");
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw PluginError(where + ": cannot load: " + dlerror());
  using EntryPoint = const PluginInfo* (*)();
  auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, kPluginEntryPoint));
  if (!entry) {
    dlclose(handle);
    throw PluginError(where + ": not a Furrow plugin (no " + kPluginEntryPoint + " entry point; define one with FURROW_PLUGIN)");
  }
  const PluginInfo* info = entry();
  const SdkVersion sdk = sdkVersion();
  if (!info || info->sdkVersionMajor != sdk.major) {
    const std::string built =
        info ? std::to_string(info->sdkVersionMajor) + "." + std::to_string(info->sdkVersionMinor) : "unknown";
    dlclose(handle);
    throw PluginError(where + ": built for Furrow SDK " + built + ", this is SDK " + std::to_string(sdk.major) + "." +
                      std::to_string(sdk.minor) + "; rebuild the plugin against this SDK");
  }
  const auto before = registry.typeNames();
  try {
    info->initialize(registry);
  } catch (const std::exception& e) { throw PluginError(where + ": initialize failed: " + e.what()); }
  // The handle is deliberately kept open: the registered types' code lives in the library.
  LoadedPlugin loaded{info->name, info->version, file, {}};
  for (const auto& name : registry.typeNames()) {
    if (!std::binary_search(before.begin(), before.end(), name)) loaded.nodeTypes.push_back(name);
  }
  return loaded;
}

std::vector<LoadedPlugin> loadPluginsFromSearchPath(Registry& registry, std::vector<std::string>& errors,
                                                    const std::string& searchPath) {
  std::string path = searchPath;
  if (path.empty()) {
    const char* env = std::getenv(kPluginPathVariable);
    path = env ? env : "";
  }
  std::vector<LoadedPlugin> loaded;
  std::stringstream folders(path);
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    }
    if (ec) {
      errors.push_back("plugin folder '" + folder + "': " + ec.message());
      continue;
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      try {
        loaded.push_back(loadPlugin(file, registry));
      } catch (const PluginError& e) { errors.push_back(e.what()); }
    }
  }
  return loaded;
}

}  // namespace furrow::graph
