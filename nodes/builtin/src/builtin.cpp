#include "furrow/nodes/builtin.h"

#include "registration.h"

#include <mutex>
#include <set>

namespace furrow::nodes {

void registerBuiltinNodes(graph::Registry& registry) {
  static std::mutex mutex;
  static std::set<graph::Registry*> done;
  std::lock_guard lock(mutex);
  if (done.count(&registry)) return;
  for (const auto& add : builtinRegistrars()) add(registry);
  done.insert(&registry);
}

graph::Registry& builtinRegistry() {
  graph::Registry& registry = graph::Registry::global();
  registerBuiltinNodes(registry);
  return registry;
}

}  // namespace furrow::nodes
