#pragma once
// The evaluation graph: push-dirty, pull-compute.
//
// Authored state is the nodes, their input values and the connections; evaluated state is the
// cached outputs. Editing (adding nodes, setting inputs, connecting) marks the affected outputs
// and everything downstream of them dirty, and computes nothing. Reading a plug computes only
// the dirty outputs it needs, each at most once; clean outputs come from the cache; branches
// nobody reads are never computed.
//
// Plugs are addressed as "node.plug". Node names are non-empty, unique, and made of letters,
// digits, '_' and '-'.
//
// Errors: an edit that is refused (unknown node or plug, wrong type, out of range, a connection
// that would close a cycle) throws GraphError and changes nothing. A compute that fails puts its
// node in an error state; reads of its outputs and of everything downstream throw ComputeError
// naming the failing node and plug; an edit upstream clears it. The rest of the graph works on.
//
// Threading: one thread edits and evaluates a graph at a time (reads compute into the cache, so
// even reads are not const). Separate graphs share nothing mutable and may be evaluated on
// separate threads concurrently, as long as the registry is not being added to.
#include "furrow/graph/registry.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace furrow::graph {

struct NodeStatistics {
  std::uint64_t computes = 0;  // compute calls, successful or not
  double seconds = 0.0;        // time inside this node's compute, upstream pulls excluded
};

struct Connection {
  std::string source;       // "node.output"
  std::string destination;  // "node.input"
};

class Graph {
 public:
  explicit Graph(const Registry& registry = Registry::global());
  ~Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  const Registry& registry() const { return registry_; }

  // ----- Authoring (the editing thread only)
  // Adds a node of a registered type; all its outputs start dirty.
  void addNode(const std::string& type, const std::string& name);
  // Removes a node and every connection to and from it (downstream is dirtied).
  void removeNode(const std::string& name);
  // Sets an input's authored value (validated against the plug spec) and dirties what it
  // affects. Setting a connected input is refused: disconnect it first.
  void setValue(const std::string& plug, Value value);
  // Restores an input's default.
  void resetValue(const std::string& plug);
  // Connects an output to an input. Refused when the input already has a source, the types do
  // not match, or the connection would close a cycle (the message lists the cycle's nodes).
  void connect(const std::string& source, const std::string& destination);
  // Removes the connection into `destination`; the input reverts to its authored value.
  void disconnect(const std::string& destination);
  // Sets the time; dirties the time-dependent outputs (only if the time changed).
  void setContext(const EvaluationContext& context);
  const EvaluationContext& context() const { return context_; }
  // Folder against which path plugs are resolved (the rig file's folder when loaded).
  void setBaseDirectory(std::filesystem::path directory);
  const std::filesystem::path& baseDirectory() const { return baseDirectory_; }

  // ----- Evaluation
  // The value of any plug: an output is computed if dirty; an input gives its source's value
  // (pulling it) or its authored value. Throws ComputeError if a compute on the way fails.
  const Value& value(const std::string& plug);
  template <class T>
  const T& get(const std::string& plug) {
    const Value& v = value(plug);
    if (const T* typed = std::get_if<T>(&v)) return *typed;
    throw GraphError("plug '" + plug + "' holds " + describeValueType(v) + ", not " +
                     std::string(valueTypeName(ValueTypeOf<T>::value)));
  }
  template <class T>
  std::shared_ptr<const T> getObject(const std::string& plug) {
    return std::dynamic_pointer_cast<const T>(get<ObjectPtr>(plug));
  }

  // ----- Introspection
  std::vector<std::string> nodeNames() const;  // in the order they were added
  bool hasNode(const std::string& name) const;
  const NodeType& nodeType(const std::string& node) const;
  // The authored value of an input (not its connection's).
  const Value& authoredValue(const std::string& plug) const;
  bool isDirty(const std::string& plug) const;
  // The source feeding `input`, if connected.
  std::optional<std::string> sourceOf(const std::string& input) const;
  std::vector<Connection> connections() const;  // in destination node, plug order
  // The node's current error message (first failing output), or empty.
  std::string nodeError(const std::string& node) const;
  std::vector<std::string> nodeWarnings(const std::string& node) const;

  // ----- Statistics (what evaluation did since the last reset)
  NodeStatistics statistics(const std::string& node) const;
  // Names of the nodes that computed at least once since the reset, in name order.
  std::vector<std::string> computedNodes() const;
  void resetStatistics();

 private:
  struct NodeState;
  struct PlugAddress {
    NodeState* node;
    int plug;
  };
  class Context;

  PlugAddress resolve(const std::string& plug) const;
  NodeState& requireNode(const std::string& name) const;
  const Value& pull(NodeState& node, int output);
  void dirtyInput(NodeState& node, int input);
  void dirtyOutput(NodeState& node, int output);
  std::vector<std::string> pathBetween(const NodeState& from, const NodeState& to) const;

  const Registry& registry_;
  std::vector<std::unique_ptr<NodeState>> nodes_;  // in insertion order
  std::map<std::string, NodeState*, std::less<>> byName_;
  EvaluationContext context_;
  std::filesystem::path baseDirectory_;
  std::uint64_t dirtyEpoch_ = 0;
  double lastPullSeconds_ = 0.0;  // inclusive time of the latest compute, for exclusive stats
};

}  // namespace furrow::graph
