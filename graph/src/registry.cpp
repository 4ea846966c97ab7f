#include "furrow/graph/registry.h"

namespace furrow::graph {

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

void Registry::add(std::shared_ptr<const NodeType> type) {
  if (types_.count(type->name())) { throw GraphError("node type '" + type->name() + "' is already registered"); }
  types_.emplace(type->name(), std::move(type));
}

const NodeType* Registry::find(std::string_view name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : it->second.get();
}

const NodeType& Registry::require(std::string_view name) const {
  if (const NodeType* type = find(name)) return *type;
  std::string known;
  for (const auto& [n, t] : types_) known += (known.empty() ? "" : ", ") + n;
  throw GraphError("unknown node type '" + std::string(name) + "' (known types: " + (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> Registry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : types_) names.push_back(name);
  return names;
}

Json Registry::describe() const {
  Json types = Json::array();
  for (const auto& [name, type] : types_) types.push_back(type->describe());
  return {{"types", types}};
}

}  // namespace furrow::graph
