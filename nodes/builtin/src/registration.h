#pragma once
// Each builtin node's .cpp adds itself to the builtin list at load time:
//     FURROW_BUILTIN_NODE(ProfileSolver, "profileSolver", 1)
#include <furrow/graph/registry.h>

#include <functional>
#include <vector>

namespace furrow::nodes {

using Registrar = std::function<void(graph::Registry&)>;
std::vector<Registrar>& builtinRegistrars();

}  // namespace furrow::nodes

#define FURROW_BUILTIN_NODE(Type, name, version)                                                                      \
  namespace {                                                                                                         \
  const bool registered_##Type = [] {                                                                                 \
    ::furrow::nodes::builtinRegistrars().push_back([](::furrow::graph::Registry& r) { r.add<Type>(name, version); }); \
    return true;                                                                                                      \
  }();                                                                                                                \
  }
