// Library-wide entry points: versions, plugins and the node type registry.
#include "c_api_internal.h"

#include <furrow/graph/plugin.h>
#include <furrow/nodes/builtin.h>

#include <filesystem>
#include <mutex>
#include <set>

using namespace furrow;
using namespace furrow::capi;

namespace {

const graph::NodeType& requireType(const char* type) {
  requireArgument(type, "type");
  const graph::NodeType* found = nodes::builtinRegistry().find(type);
  if (!found) {
    std::string known;
    for (const auto& name : nodes::builtinRegistry().typeNames()) known += (known.empty() ? "" : ", ") + name;
    fail(FURROW_ERROR_UNKNOWN_NODE_TYPE, std::string("unknown node type '") + type + "'; known types: " + known);
  }
  return *found;
}

void fillTypeInfo(const graph::NodeType& type, FurrowNodeTypeInfo& info) {
  info.name = type.name().c_str();
  info.version = type.version();
  info.doc = type.doc().c_str();
  info.plug_count = type.plugs().size();
}

const graph::PlugSpec& requireTypePlug(const graph::NodeType& type, size_t index) {
  if (index >= type.plugs().size()) {
    fail(FURROW_ERROR_INVALID_ARGUMENT, "plug index " + std::to_string(index) + " out of range: type '" + type.name() + "' has " +
                                            std::to_string(type.plugs().size()) + " plugs");
  }
  return type.plugs()[index];
}

}  // namespace

extern "C" {

const char* furrow_version(void) { return FURROW_VERSION_STRING; }

int furrow_c_api_version(void) { return FURROW_C_API_VERSION; }

FurrowStatus furrow_load_plugin(const char* path) {
  return guard(FURROW_ERROR_PLUGIN, [&] {
    requireArgument(path, "path");
    // The graph would run a plugin's initialize again (and refuse its types as duplicates);
    // hosts load plugins from several places, so a file already loaded is not loaded twice.
    static std::mutex mutex;
    static std::set<std::filesystem::path> loaded;
    std::error_code error;
    std::filesystem::path file = std::filesystem::weakly_canonical(path, error);
    if (error) file = path;
    std::lock_guard lock(mutex);
    if (loaded.count(file)) return;
    graph::loadPlugin(file, nodes::builtinRegistry());
    loaded.insert(file);
  });
}

FurrowStatus furrow_node_type_count(size_t* count) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(count, "count");
    *count = nodes::builtinRegistry().typeNames().size();
  });
}

FurrowStatus furrow_node_type_at(size_t index, FurrowNodeTypeInfo* info) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(info, "info");
    const graph::Registry& registry = nodes::builtinRegistry();
    const auto names = registry.typeNames();
    if (index >= names.size()) {
      fail(FURROW_ERROR_INVALID_ARGUMENT, "node type index " + std::to_string(index) +
                                              " out of range: " + std::to_string(names.size()) + " types are registered");
    }
    fillTypeInfo(*registry.find(names[index]), *info);
  });
}

FurrowStatus furrow_node_type_find(const char* type, FurrowNodeTypeInfo* info) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(info, "info");
    fillTypeInfo(requireType(type), *info);
  });
}

FurrowStatus furrow_node_type_plug(const char* type, size_t index, FurrowPlugInfo* info) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(info, "info");
    fillPlugInfo(requireTypePlug(requireType(type), index), *info);
  });
}

FurrowStatus furrow_node_type_plug_choice(const char* type, size_t plug_index, size_t choice_index, const char** choice) {
  return guard(FURROW_ERROR_INTERNAL, [&] {
    requireArgument(choice, "choice");
    const graph::PlugSpec& spec = requireTypePlug(requireType(type), plug_index);
    if (choice_index >= spec.choices.size()) {
      fail(FURROW_ERROR_INVALID_ARGUMENT, "choice index " + std::to_string(choice_index) + " out of range: plug '" + spec.name +
                                              "' has " + std::to_string(spec.choices.size()) + " choices");
    }
    *choice = spec.choices[choice_index].c_str();
  });
}

}  // extern "C"
