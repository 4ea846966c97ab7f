#include "furrow/graph/graph.h"

#include <algorithm>
#include <deque>

namespace furrow::graph {

struct Graph::NodeState {
  struct Plug {
    Value authored;                     // inputs: the value set by the user (or the default)
    std::optional<PlugAddress> source;  // inputs: the connection feeding it
    Value cached;                       // outputs: last computed value, stale while dirty
    bool dirty = true;
    bool failed = false;  // outputs: the last compute of this output failed
    std::string error, errorNode, errorPlug;
    std::vector<PlugAddress> readers;  // outputs: inputs connected to it
    std::uint64_t epoch = 0;           // last dirty propagation that visited this plug
  };

  std::string name;
  const NodeType* type = nullptr;
  std::unique_ptr<Node> impl;
  std::vector<Plug> plugs;
  NodeStatistics stats;
  std::vector<std::string> warnings;
  bool computing = false;

  const PlugSpec& spec(int plug) const { return type->plugs()[plug]; }
  bool isOutput(int plug) const { return spec(plug).direction == Direction::Out; }
  std::string where(int plug) const { return "node '" + name + "' plug '" + spec(plug).name + "'"; }
};

namespace {

using Clock = std::chrono::steady_clock;

bool validNodeName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(),
                                      [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

}  // namespace

// The ComputeContext the graph hands to one compute call.
class Graph::Context final : public ComputeContext {
 public:
  Context(Graph& graph, NodeState& node, int requested) : graph_(graph), node_(node), requested_(requested) {}

  const std::string& nodeName() const override { return node_.name; }
  const std::string& requested() const override { return node_.spec(requested_).name; }

  const Value& input(std::string_view name) override {
    const int plug = findPlug(name, Direction::In);
    const auto& state = node_.plugs[plug];
    if (!state.source) return state.authored;
    // The upstream compute's time is its own, not ours: pull() reports it in lastPullSeconds_.
    graph_.lastPullSeconds_ = 0.0;
    try {
      const Value& value = graph_.pull(*state.source->node, state.source->plug);
      upstreamSeconds += graph_.lastPullSeconds_;
      return value;
    } catch (...) {
      upstreamSeconds += graph_.lastPullSeconds_;
      throw;
    }
  }

  void set(std::string_view name, Value value) override {
    const int plug = findPlug(name, Direction::Out);
    const PlugSpec& spec = node_.spec(plug);
    if (!valueHasType(value, spec.type)) {
      throw GraphError(node_.where(plug) + ": compute set " + describeValueType(value) + ", the plug is " +
                       std::string(valueTypeName(spec.type)));
    }
    if (spec.type == ValueType::Object) {
      const auto& object = std::get<ObjectPtr>(value);
      if (!object || (!spec.objectType.empty() && object->typeName() != spec.objectType)) {
        throw GraphError(node_.where(plug) + ": compute set " + describeValueType(value) + ", the plug is object " +
                         spec.objectType);
      }
    }
    for (auto& [p, v] : results) {
      if (p == plug) {
        v = std::move(value);
        return;
      }
    }
    results.emplace_back(plug, std::move(value));
  }

  const Value& previous(std::string_view name) const override { return node_.plugs[findPlug(name, Direction::Out)].cached; }
  const EvaluationContext& context() const override { return graph_.context_; }
  std::filesystem::path resolvePath(const std::string& path) const override {
    std::filesystem::path p(path);
    if (p.is_absolute() || graph_.baseDirectory_.empty()) return p;
    return graph_.baseDirectory_ / p;
  }
  void warn(std::string message) override { warnings.push_back(std::move(message)); }

  std::vector<std::pair<int, Value>> results;
  std::vector<std::string> warnings;
  double upstreamSeconds = 0.0;

 private:
  int findPlug(std::string_view name, Direction direction) const {
    const int plug = node_.type->findPlug(name);
    if (plug < 0 || node_.spec(plug).direction != direction) {
      throw GraphError("node '" + node_.name + "': compute used unknown " +
                       (direction == Direction::In ? "input '" : "output '") + std::string(name) + "'");
    }
    return plug;
  }

  Graph& graph_;
  NodeState& node_;
  int requested_;
};

Graph::Graph(const Registry& registry) : registry_(registry) {}
Graph::~Graph() = default;

Graph::NodeState& Graph::requireNode(const std::string& name) const {
  auto it = byName_.find(name);
  if (it == byName_.end()) throw GraphError("no node named '" + name + "'");
  return *it->second;
}

Graph::PlugAddress Graph::resolve(const std::string& plug) const {
  const auto dot = plug.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == plug.size()) {
    throw GraphError("'" + plug + "' is not a plug address; write it as node.plug");
  }
  NodeState& node = requireNode(plug.substr(0, dot));
  const std::string plugName = plug.substr(dot + 1);
  const int index = node.type->findPlug(plugName);
  if (index < 0) {
    std::string known;
    for (const auto& p : node.type->plugs()) known += (known.empty() ? "" : ", ") + p.name;
    throw GraphError("node '" + node.name + "' (" + node.type->name() + ") has no plug '" + plugName + "' (plugs: " + known +
                     ")");
  }
  return {&node, index};
}

void Graph::addNode(const std::string& type, const std::string& name) {
  if (!validNodeName(name)) { throw GraphError("invalid node name '" + name + "': use letters, digits, '_' and '-'"); }
  if (byName_.count(name)) throw GraphError("a node named '" + name + "' already exists");
  const NodeType& nodeType = registry_.require(type);
  auto node = std::make_unique<NodeState>();
  node->name = name;
  node->type = &nodeType;
  node->impl = nodeType.create();
  node->plugs.resize(nodeType.plugs().size());
  for (size_t i = 0; i < node->plugs.size(); ++i) {
    if (!node->isOutput(static_cast<int>(i))) node->plugs[i].authored = nodeType.plugs()[i].defaultValue;
  }
  byName_.emplace(name, node.get());
  nodes_.push_back(std::move(node));
}

void Graph::removeNode(const std::string& name) {
  NodeState& node = requireNode(name);
  ++dirtyEpoch_;
  for (size_t i = 0; i < node.plugs.size(); ++i) {
    auto& plug = node.plugs[i];
    if (plug.source) {
      auto& readers = plug.source->node->plugs[plug.source->plug].readers;
      std::erase_if(readers, [&](const PlugAddress& r) { return r.node == &node; });
    }
    for (const PlugAddress& reader : plug.readers) {
      reader.node->plugs[reader.plug].source.reset();
      dirtyInput(*reader.node, reader.plug);
    }
  }
  byName_.erase(name);
  std::erase_if(nodes_, [&](const auto& n) { return n.get() == &node; });
}

void Graph::setValue(const std::string& plug, Value value) {
  const PlugAddress address = resolve(plug);
  NodeState& node = *address.node;
  if (node.isOutput(address.plug)) {
    throw GraphError(node.where(address.plug) + " is an output; outputs are computed, not set");
  }
  auto& state = node.plugs[address.plug];
  if (state.source) {
    throw GraphError(node.where(address.plug) + " is connected from '" + state.source->node->name + "." +
                     state.source->node->spec(state.source->plug).name + "'; disconnect it before setting a value");
  }
  Value checked = validatePlugValue(node.spec(address.plug), std::move(value), node.where(address.plug));
  state.authored = std::move(checked);
  ++dirtyEpoch_;
  dirtyInput(node, address.plug);
}

void Graph::resetValue(const std::string& plug) {
  const PlugAddress address = resolve(plug);
  setValue(plug, address.node->spec(address.plug).defaultValue);
}

std::vector<std::string> Graph::pathBetween(const NodeState& from, const NodeState& to) const {
  // Breadth-first downstream walk from `from`, so the reported cycle is a shortest one.
  std::map<const NodeState*, const NodeState*> parent{{&from, nullptr}};
  std::deque<const NodeState*> queue{&from};
  while (!queue.empty()) {
    const NodeState* node = queue.front();
    queue.pop_front();
    if (node == &to) {
      std::vector<std::string> path;
      for (const NodeState* n = node; n; n = parent[n]) path.push_back(n->name);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (const auto& plug : node->plugs) {
      for (const PlugAddress& reader : plug.readers) {
        if (parent.emplace(reader.node, node).second) queue.push_back(reader.node);
      }
    }
  }
  return {};
}

void Graph::connect(const std::string& source, const std::string& destination) {
  const PlugAddress src = resolve(source);
  const PlugAddress dst = resolve(destination);
  if (!src.node->isOutput(src.plug)) {
    throw GraphError("cannot connect from " + src.node->where(src.plug) + ": it is an input");
  }
  if (dst.node->isOutput(dst.plug)) {
    throw GraphError("cannot connect into " + dst.node->where(dst.plug) + ": it is an output");
  }
  const PlugSpec& from = src.node->spec(src.plug);
  const PlugSpec& to = dst.node->spec(dst.plug);
  const bool objectsMatch = from.type != ValueType::Object || to.objectType.empty() || from.objectType == to.objectType;
  if (from.type != to.type || !objectsMatch) {
    auto typeText = [](const PlugSpec& s) {
      return std::string(valueTypeName(s.type)) + (s.objectType.empty() ? "" : " " + s.objectType);
    };
    throw GraphError("cannot connect '" + source + "' (" + typeText(from) + ") to '" + destination + "' (" + typeText(to) +
                     "): types differ");
  }
  auto& state = dst.node->plugs[dst.plug];
  if (state.source) {
    throw GraphError(dst.node->where(dst.plug) + " is already connected from '" + state.source->node->name + "." +
                     state.source->node->spec(state.source->plug).name + "'; disconnect it first");
  }
  const auto cycle = pathBetween(*dst.node, *src.node);
  if (!cycle.empty()) {
    std::string text;
    for (const auto& n : cycle) text += n + " -> ";
    throw GraphError("connecting '" + source + "' to '" + destination + "' would close a cycle: " + text + dst.node->name);
  }
  state.source = src;
  src.node->plugs[src.plug].readers.push_back(dst);
  ++dirtyEpoch_;
  dirtyInput(*dst.node, dst.plug);
}

void Graph::disconnect(const std::string& destination) {
  const PlugAddress dst = resolve(destination);
  auto& state = dst.node->plugs[dst.plug];
  if (!state.source) throw GraphError(dst.node->where(dst.plug) + " is not connected");
  auto& readers = state.source->node->plugs[state.source->plug].readers;
  std::erase_if(readers, [&](const PlugAddress& r) { return r.node == dst.node && r.plug == dst.plug; });
  state.source.reset();
  ++dirtyEpoch_;
  dirtyInput(*dst.node, dst.plug);
}

void Graph::setContext(const EvaluationContext& context) {
  const bool changed = context.time != context_.time || context.frame != context_.frame || context.fps != context_.fps;
  context_ = context;
  if (!changed) return;
  ++dirtyEpoch_;
  for (auto& node : nodes_) {
    for (int output : node->type->timeDependentOutputs()) dirtyOutput(*node, output);
  }
}

void Graph::setBaseDirectory(std::filesystem::path directory) {
  baseDirectory_ = std::move(directory);
  ++dirtyEpoch_;
  for (auto& node : nodes_) {
    for (size_t i = 0; i < node->plugs.size(); ++i) {
      if (node->spec(static_cast<int>(i)).isPath) dirtyInput(*node, static_cast<int>(i));
    }
  }
}

void Graph::dirtyInput(NodeState& node, int input) {
  for (int output : node.type->affectedOutputs(input)) dirtyOutput(node, output);
}

void Graph::dirtyOutput(NodeState& node, int output) {
  auto& plug = node.plugs[output];
  if (plug.epoch == dirtyEpoch_) return;
  plug.epoch = dirtyEpoch_;
  plug.dirty = true;
  plug.failed = false;
  for (const PlugAddress& reader : plug.readers) dirtyInput(*reader.node, reader.plug);
}

const Value& Graph::pull(NodeState& node, int output) {
  auto& plug = node.plugs[output];
  if (!plug.dirty) {
    if (plug.failed) throw ComputeError(plug.error, plug.errorNode, plug.errorPlug);
    return plug.cached;
  }
  if (node.computing) {
    throw ComputeError(node.where(output) + ": re-entered while computing", node.name, node.spec(output).name);
  }
  Context context(*this, node, output);
  std::optional<ComputeError> failure;
  node.computing = true;
  const auto start = Clock::now();
  try {
    node.impl->compute(context);
    const bool setRequested =
        std::any_of(context.results.begin(), context.results.end(), [&](const auto& r) { return r.first == output; });
    if (!setRequested) throw GraphError("compute did not set this output");
  } catch (const ComputeError& upstream) { failure.emplace(upstream); } catch (const std::exception& e) {
    const std::string what = e.what();
    const std::string prefix = node.where(output);
    failure.emplace(what.rfind("node '" + node.name + "'", 0) == 0 ? what : prefix + ": " + what, node.name,
                    node.spec(output).name);
  } catch (...) { failure.emplace(node.where(output) + ": unknown exception", node.name, node.spec(output).name); }
  node.computing = false;
  const double inclusiveSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  node.stats.computes += 1;
  node.stats.seconds += inclusiveSeconds - context.upstreamSeconds;
  lastPullSeconds_ = inclusiveSeconds;
  node.warnings = std::move(context.warnings);
  if (failure) {
    plug.dirty = false;
    plug.failed = true;
    plug.error = failure->what();
    plug.errorNode = failure->node;
    plug.errorPlug = failure->plug;
    throw *failure;
  }
  for (auto& [index, value] : context.results) {
    auto& out = node.plugs[index];
    if (!out.dirty) continue;
    out.cached = std::move(value);
    out.dirty = false;
    out.failed = false;
  }
  return plug.cached;
}

const Value& Graph::value(const std::string& plug) {
  const PlugAddress address = resolve(plug);
  NodeState& node = *address.node;
  if (node.isOutput(address.plug)) return pull(node, address.plug);
  const auto& state = node.plugs[address.plug];
  if (state.source) return pull(*state.source->node, state.source->plug);
  return state.authored;
}

std::vector<std::string> Graph::nodeNames() const {
  std::vector<std::string> names;
  for (const auto& node : nodes_) names.push_back(node->name);
  return names;
}

bool Graph::hasNode(const std::string& name) const { return byName_.count(name) > 0; }

const NodeType& Graph::nodeType(const std::string& node) const { return *requireNode(node).type; }

const Value& Graph::authoredValue(const std::string& plug) const {
  const PlugAddress address = resolve(plug);
  if (address.node->isOutput(address.plug)) {
    throw GraphError(address.node->where(address.plug) + " is an output; it has no authored value");
  }
  return address.node->plugs[address.plug].authored;
}

bool Graph::isDirty(const std::string& plug) const {
  const PlugAddress address = resolve(plug);
  return address.node->plugs[address.plug].dirty;
}

std::optional<std::string> Graph::sourceOf(const std::string& input) const {
  const PlugAddress address = resolve(input);
  const auto& source = address.node->plugs[address.plug].source;
  if (!source) return std::nullopt;
  return source->node->name + "." + source->node->spec(source->plug).name;
}

std::vector<Connection> Graph::connections() const {
  std::vector<Connection> out;
  for (const auto& node : nodes_) {
    for (size_t i = 0; i < node->plugs.size(); ++i) {
      const auto& source = node->plugs[i].source;
      if (!source) continue;
      out.push_back({source->node->name + "." + source->node->spec(source->plug).name,
                     node->name + "." + node->spec(static_cast<int>(i)).name});
    }
  }
  return out;
}

std::string Graph::nodeError(const std::string& name) const {
  const NodeState& node = requireNode(name);
  for (const auto& plug : node.plugs) {
    if (!plug.dirty && plug.failed) return plug.error;
  }
  return {};
}

std::vector<std::string> Graph::nodeWarnings(const std::string& node) const { return requireNode(node).warnings; }

NodeStatistics Graph::statistics(const std::string& node) const { return requireNode(node).stats; }

std::vector<std::string> Graph::computedNodes() const {
  std::vector<std::string> names;
  for (const auto& [name, node] : byName_) {
    if (node->stats.computes > 0) names.push_back(name);
  }
  return names;
}

void Graph::resetStatistics() {
  for (auto& node : nodes_) node->stats = {};
}

}  // namespace furrow::graph
