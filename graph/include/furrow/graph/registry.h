#pragma once
// The registry of node types.
//
// Types are added once (at start-up, or when a plugin loads) and then only read: a registry
// that is no longer being added to may be read by any number of threads, which is what
// concurrent evaluation of separate graphs needs. Hosts build their UIs from describe().
#include "furrow/graph/node.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace furrow::graph {

class Registry {
 public:
  // The process-wide registry: builtin node types and loaded plugins register here.
  static Registry& global();

  // Registers `T` (with `static void declare(NodeTypeBuilder&)`, default-constructible) under
  // `name` and `version`. Throws GraphError if the name is taken or the declaration is wrong.
  template <class T>
  void add(std::string name, int version) {
    NodeTypeBuilder builder(std::move(name), version);
    T::declare(builder);
    builder.factory([] { return std::make_unique<T>(); });
    add(builder.build());
  }
  void add(std::shared_ptr<const NodeType> type);

  // The type called `name`, or nullptr.
  const NodeType* find(std::string_view name) const;
  // Like find, but throws GraphError listing the known types.
  const NodeType& require(std::string_view name) const;
  // Registered type names, sorted.
  std::vector<std::string> typeNames() const;
  // {"types": [NodeType::describe(), ...]} in name order.
  Json describe() const;

 private:
  std::map<std::string, std::shared_ptr<const NodeType>, std::less<>> types_;
};

}  // namespace furrow::graph
