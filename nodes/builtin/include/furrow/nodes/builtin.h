#pragma once
// The builtin node types of Furrow.
#include <furrow/graph/registry.h>

namespace furrow::nodes {

// Registers every builtin node type on `registry` (once; further calls do nothing).
void registerBuiltinNodes(graph::Registry& registry);

// The global registry with the builtin types registered: what hosts normally use.
graph::Registry& builtinRegistry();

}  // namespace furrow::nodes
