#include "furrow/nodes/builtin.h"

#include "registration.h"

#include <furrow/graph/errors.h>

#include <mutex>
#include <set>

namespace furrow::nodes {

void registerBuiltinNodes(graph::Registry& registry) {
  static std::mutex mutex;
  static std::set<graph::Registry*> done;
  std::lock_guard lock(mutex);
  if (done.count(&registry)) return;
  // All or nothing: declarations are checked on a scratch registry and names against the target
  // first, so a bad declaration or a clash leaves `registry` untouched (and a retry can work).
  graph::Registry staging;
  for (const auto& add : builtinRegistrars()) add(staging);
  for (const auto& name : staging.typeNames())
    if (registry.find(name)) throw graph::GraphError("builtin node type '" + name + "' is already registered (by a plugin?)");
  for (const auto& add : builtinRegistrars()) add(registry);
  done.insert(&registry);
}

graph::Registry& builtinRegistry() {
  graph::Registry& registry = graph::Registry::global();
  registerBuiltinNodes(registry);
  return registry;
}

}  // namespace furrow::nodes
