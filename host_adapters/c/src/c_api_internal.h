#pragma once
// Shared plumbing of the C API: the handle structs, the exception guard every entry point runs
// its body in, and "node.plug" resolution with precise error codes.
#include "furrow/c/furrow.h"

#include <furrow/graph/graph.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

struct FurrowGraph {
  std::unique_ptr<furrow::graph::Graph> graph;
  // Storage of the strings this graph hands out; valid until the next call with the graph.
  std::string text;
  std::vector<std::string> list;
};

struct FurrowObject {
  furrow::graph::ObjectPtr object;  // never null
  std::string typeName;
  mutable std::once_flag summaryOnce;  // the summary is built on first request, by any thread
  mutable std::string summary;
};

namespace furrow::capi {

// A failure with its status; thrown inside entry points, turned into a return by guard().
struct Failure {
  FurrowStatus status;
  std::string message;
};
[[noreturn]] void fail(FurrowStatus status, std::string message);

void clearLastError() noexcept;
// Maps the exception being handled to a status and records its message. A GraphError (a
// refused edit or value, whose message already says what is wrong) gets `graphErrorStatus`.
FurrowStatus translateCurrentException(FurrowStatus graphErrorStatus) noexcept;

// Runs an entry point's body; no exception escapes.
template <class Body>
FurrowStatus guard(FurrowStatus graphErrorStatus, Body&& body) noexcept {
  try {
    body();
    clearLastError();
    return FURROW_OK;
  } catch (...) { return translateCurrentException(graphErrorStatus); }
}

// INVALID_ARGUMENT naming the argument if `pointer` is NULL.
void requireArgument(const void* pointer, const char* name);
graph::Graph& graphOf(FurrowGraph* graph);

struct ResolvedPlug {
  std::string address;  // "node.plug"
  std::string node;
  const graph::PlugSpec* spec;
};
// Splits and checks "node.plug": INVALID_ARGUMENT (no '.'), UNKNOWN_NODE, UNKNOWN_PLUG.
ResolvedPlug resolvePlug(graph::Graph& graph, const char* address);
// UNKNOWN_NODE unless the graph has the node.
void requireNode(graph::Graph& graph, const char* node);

// The C names of value types ("double", "vec3[]", ...), static storage.
const char* typeNameOf(graph::ValueType type);
void fillPlugInfo(const graph::PlugSpec& spec, FurrowPlugInfo& info);

}  // namespace furrow::capi
