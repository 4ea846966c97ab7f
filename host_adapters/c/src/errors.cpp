// The error side of the C API: the per-thread message, the exception-to-status translation and
// the checks that give precise codes before the graph is asked.
#include "c_api_internal.h"

#include <furrow/graph/errors.h>

#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>

namespace furrow::capi {
namespace {

thread_local std::string lastError;

FurrowStatus record(FurrowStatus status, const char* message) noexcept {
  try {
    lastError = message;
  } catch (...) {
    lastError.clear();  // no memory for the message: the status still says what happened
  }
  return status;
}

}  // namespace

void fail(FurrowStatus status, std::string message) { throw Failure{status, std::move(message)}; }

void clearLastError() noexcept { lastError.clear(); }

FurrowStatus translateCurrentException(FurrowStatus graphErrorStatus) noexcept {
  try {
    throw;
  } catch (const Failure& failure) {
    return record(failure.status, failure.message.c_str());
  } catch (const graph::ComputeError& e) { return record(FURROW_ERROR_COMPUTE, e.what()); } catch (const graph::RigLoadError& e) {
    return record(FURROW_ERROR_RIG_LOAD, e.what());
  } catch (const graph::PluginError& e) { return record(FURROW_ERROR_PLUGIN, e.what()); } catch (const graph::GraphError& e) {
    return record(graphErrorStatus, e.what());
  } catch (const nlohmann::json::exception& e) {
    return record(FURROW_ERROR_INVALID_VALUE, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return record(FURROW_ERROR_FILE, e.what());
  } catch (const std::bad_alloc&) {
    return record(FURROW_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) { return record(FURROW_ERROR_INTERNAL, e.what()); } catch (...) {
    return record(FURROW_ERROR_INTERNAL, "unknown exception");
  }
}

void requireArgument(const void* pointer, const char* name) {
  if (!pointer) fail(FURROW_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' is NULL");
}

graph::Graph& graphOf(FurrowGraph* graph) {
  requireArgument(graph, "graph");
  return *graph->graph;
}

void requireNode(graph::Graph& graph, const char* node) {
  requireArgument(node, "node");
  if (!graph.hasNode(node)) fail(FURROW_ERROR_UNKNOWN_NODE, std::string("no node '") + node + "' in the graph");
}

ResolvedPlug resolvePlug(graph::Graph& graph, const char* address) {
  requireArgument(address, "plug");
  ResolvedPlug plug{address, {}, nullptr};
  const auto dot = plug.address.find('.');
  if (dot == std::string::npos) {
    fail(FURROW_ERROR_INVALID_ARGUMENT, "plug address '" + plug.address + "' is not of the form node.plug");
  }
  plug.node = plug.address.substr(0, dot);
  const std::string name = plug.address.substr(dot + 1);
  if (!graph.hasNode(plug.node)) {
    fail(FURROW_ERROR_UNKNOWN_NODE, "no node '" + plug.node + "' in the graph (plug '" + plug.address + "')");
  }
  const graph::NodeType& type = graph.nodeType(plug.node);
  const int index = type.findPlug(name);
  if (index < 0) {
    std::string known;
    for (const auto& spec : type.plugs()) known += (known.empty() ? "" : ", ") + spec.name;
    fail(FURROW_ERROR_UNKNOWN_PLUG,
         "node '" + plug.node + "' (type '" + type.name() + "') has no plug '" + name + "'; its plugs: " + known);
  }
  plug.spec = &type.plugs()[static_cast<size_t>(index)];
  return plug;
}

const char* typeNameOf(graph::ValueType type) {
  // Copies of the graph's names (string_views, not guaranteed NUL-terminated) made once.
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (int t = 0; t <= static_cast<int>(graph::ValueType::Object); ++t) {
      all.emplace_back(graph::valueTypeName(static_cast<graph::ValueType>(t)));
    }
    return all;
  }();
  return names[static_cast<size_t>(type)].c_str();
}

void fillPlugInfo(const graph::PlugSpec& spec, FurrowPlugInfo& info) {
  info.name = spec.name.c_str();
  info.direction = spec.direction == graph::Direction::In ? FURROW_INPUT : FURROW_OUTPUT;
  info.type = static_cast<FurrowValueType>(spec.type);
  info.type_name = typeNameOf(spec.type);
  info.object_type = spec.objectType.c_str();
  info.doc = spec.doc.c_str();
  info.has_minimum = spec.minimum.has_value();
  info.has_maximum = spec.maximum.has_value();
  info.minimum = spec.minimum.value_or(0.0);
  info.maximum = spec.maximum.value_or(0.0);
  info.is_path = spec.isPath;
  info.choice_count = spec.choices.size();
}

}  // namespace furrow::capi

using namespace furrow::capi;

extern "C" {

const char* furrow_last_error(void) { return lastError.c_str(); }

const char* furrow_status_name(FurrowStatus status) {
  switch (status) {
    case FURROW_OK:
      return "FURROW_OK";
    case FURROW_ERROR_INVALID_ARGUMENT:
      return "FURROW_ERROR_INVALID_ARGUMENT";
    case FURROW_ERROR_UNKNOWN_NODE_TYPE:
      return "FURROW_ERROR_UNKNOWN_NODE_TYPE";
    case FURROW_ERROR_UNKNOWN_NODE:
      return "FURROW_ERROR_UNKNOWN_NODE";
    case FURROW_ERROR_UNKNOWN_PLUG:
      return "FURROW_ERROR_UNKNOWN_PLUG";
    case FURROW_ERROR_WRONG_TYPE:
      return "FURROW_ERROR_WRONG_TYPE";
    case FURROW_ERROR_INVALID_VALUE:
      return "FURROW_ERROR_INVALID_VALUE";
    case FURROW_ERROR_INVALID_EDIT:
      return "FURROW_ERROR_INVALID_EDIT";
    case FURROW_ERROR_COMPUTE:
      return "FURROW_ERROR_COMPUTE";
    case FURROW_ERROR_FILE:
      return "FURROW_ERROR_FILE";
    case FURROW_ERROR_RIG_LOAD:
      return "FURROW_ERROR_RIG_LOAD";
    case FURROW_ERROR_PLUGIN:
      return "FURROW_ERROR_PLUGIN";
    case FURROW_ERROR_NOT_A_MESH:
      return "FURROW_ERROR_NOT_A_MESH";
    case FURROW_ERROR_OUT_OF_MEMORY:
      return "FURROW_ERROR_OUT_OF_MEMORY";
    case FURROW_ERROR_INTERNAL:
      return "FURROW_ERROR_INTERNAL";
  }
  return "FURROW_UNKNOWN_STATUS";
}

}  // extern "C"
