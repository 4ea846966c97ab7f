#pragma once
// Node plugins: shared libraries that register node types, like Maya's initializePlugin.
//
// A plugin defines one entry point with FURROW_PLUGIN:
//
//     static void initialize(furrow::graph::Registry& registry) {
//       registry.add<MyNode>("myNode", 1);
//     }
//     FURROW_PLUGIN("myPlugin", "1.0", initialize)
//
// The entry point records the SDK major version the plugin was compiled against; a plugin built
// for another major version is refused with a message naming both versions. Loaded plugins stay
// loaded for the life of the process (their node types' code lives in them).
#include "furrow/graph/registry.h"
#include "furrow/graph/version.h"

#include <filesystem>
#include <string>
#include <vector>

namespace furrow::graph {

// What a plugin's entry point returns. Layout fixed for all SDK versions of a major version.
struct PluginInfo {
  int sdkVersionMajor;
  int sdkVersionMinor;
  const char* name;
  const char* version;
  void (*initialize)(Registry& registry);
};

inline constexpr const char* kPluginEntryPoint = "furrowPluginInfo";
inline constexpr const char* kPluginPathVariable = "FURROW_PLUGIN_PATH";

struct LoadedPlugin {
  std::string name;
  std::string version;
  std::filesystem::path file;
  std::vector<std::string> nodeTypes;  // the types it registered
};

// Loads one plugin and runs its initialize on `registry`. Throws PluginError for a missing file,
// a file that is not a shared library, no entry point, an incompatible SDK major version, or an
// initialize that threw (the types it registered before throwing stay registered).
LoadedPlugin loadPlugin(const std::filesystem::path& file, Registry& registry = Registry::global());

// Loads every *.so in the folders of `searchPath` (':'-separated; by default the value of
// FURROW_PLUGIN_PATH), in name order per folder. Plugins that fail are reported in `errors`
// and do not stop the others.
std::vector<LoadedPlugin> loadPluginsFromSearchPath(Registry& registry, std::vector<std::string>& errors,
                                                    const std::string& searchPath = "");

}  // namespace furrow::graph

#define FURROW_PLUGIN(NAME, VERSION, INITIALIZE)                                                                     \
  extern "C" __attribute__((visibility("default"))) const ::furrow::graph::PluginInfo* furrowPluginInfo() {          \
    static const ::furrow::graph::PluginInfo info{FURROW_SDK_VERSION_MAJOR, FURROW_SDK_VERSION_MINOR, NAME, VERSION, \
                                                  INITIALIZE};                                                       \
    return &info;                                                                                                    \
  }
