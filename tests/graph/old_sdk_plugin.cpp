// A plugin that claims to be built for SDK 99: the loader must refuse it.
#include <furrow/graph/plugin.h>

extern "C" __attribute__((visibility("default"))) const furrow::graph::PluginInfo* furrowPluginInfo() {
  static const furrow::graph::PluginInfo info{99, 0, "fromTheFuture", "1.0", nullptr};
  return &info;
}
