#pragma once
// Node types: the contract a node kind declares once, at registration.
//
// A node type has a name, a type version, documentation, and a fixed list of plugs. Each plug
// has a name, a direction, a value type (and, for objects, the object type), a default, an
// optional range or choice list, and documentation. The type also declares which inputs affect
// which outputs (Maya's attributeAffects, Gaffer's affects()): the graph dirties exactly those
// outputs when an input changes, and nothing else. Outputs may also depend on the evaluation
// time. Every output must be affected by an input, or be declared time-dependent or constant:
// an output nothing affects would be computed once and never dirtied (a silently stale cache),
// so build() refuses it. Types are immutable once registered and may be read by any number of
// threads.
#include "furrow/graph/plug.h"
#include "furrow/graph/value.h"

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace furrow::graph {

class Node;

enum class Direction { In, Out };

struct PlugSpec {
  std::string name;
  Direction direction = Direction::In;
  ValueType type = ValueType::Double;
  std::string objectType;         // for ValueType::Object: the required Object::typeName()
  Value defaultValue;             // inputs only; objects default to empty (null)
  std::optional<double> minimum;  // numeric types and numeric arrays, element-wise, inclusive
  std::optional<double> maximum;
  std::vector<std::string> choices;  // strings only: the allowed values
  bool isPath = false;               // strings only: a file path, resolved relative to the rig file
  bool allowNonFinite = false;       // by default NaN and infinity are refused
  std::string doc;
};

// Rewrites the authored values of a node saved with an older type version, in place.
// `fromVersion` is the version in the file; values is the node's "values" object.
using Migration = std::function<void(int fromVersion, Json& values)>;

class NodeType {
 public:
  const std::string& name() const { return name_; }
  int version() const { return version_; }
  const std::string& doc() const { return doc_; }
  const std::vector<PlugSpec>& plugs() const { return plugs_; }
  // Index of the plug called `name`, or -1.
  int findPlug(std::string_view name) const;
  // Outputs affected by input `inputIndex` (plug indices).
  const std::vector<int>& affectedOutputs(int inputIndex) const { return affects_[inputIndex]; }
  // Outputs that change with the evaluation context's time.
  const std::vector<int>& timeDependentOutputs() const { return timeDependent_; }
  // Outputs declared constant: computed once per node, affected by no input and not by time.
  const std::vector<int>& constantOutputs() const { return constant_; }
  const Migration& migration() const { return migration_; }
  std::unique_ptr<Node> create() const;
  // Introspection for hosts: name, version, doc, plugs with types, defaults, ranges and docs.
  Json describe() const;

 private:
  friend class NodeTypeBuilder;
  std::string name_;
  int version_ = 1;
  std::string doc_;
  std::vector<PlugSpec> plugs_;
  std::vector<std::vector<int>> affects_;  // per plug; empty for outputs
  std::vector<int> timeDependent_;
  std::vector<int> constant_;
  Migration migration_;
  std::function<std::unique_ptr<Node>()> factory_;
};

// Declares a node type. Passed to `T::declare(NodeTypeBuilder&)` by Registry::add<T>. Plugs
// are best declared through typed handles (plug.h), the node's own names for them:
//
//     struct Plugs {
//       static constexpr Input<double> a{"a"}, b{"b"};
//       static constexpr Output<double> sum{"sum"};
//     };
//     static void declare(NodeTypeBuilder& t) {
//       t.doc("Adds two numbers.");
//       t.input(Plugs::a, 0.0).doc("First term.");
//       t.input(Plugs::b, 0.0).range(-10, 10);
//       t.output(Plugs::sum);
//       t.affects({Plugs::a, Plugs::b}, {Plugs::sum});
//     }
//
// The handle overloads forward to the string ones (`t.input("a", 0.0)`,
// `t.output("sum", ValueType::Double)`, `t.affects({"a", "b"}, {"sum"})`), which declare the same
// type and stay for hosts and code that build types at run time.
//
// Mistakes in a declaration (duplicate plug, default out of range, affects naming an unknown
// plug, an output that no input affects and that is declared neither timeDependent nor
// constant) throw GraphError at registration, naming the type and plug.
class NodeTypeBuilder {
 public:
  class PlugBuilder {
   public:
    PlugBuilder& doc(std::string text);
    PlugBuilder& range(double minimum, double maximum);
    PlugBuilder& minimum(double value);
    PlugBuilder& maximum(double value);
    PlugBuilder& choices(std::vector<std::string> allowed);
    PlugBuilder& path();
    PlugBuilder& allowNonFinite();

   private:
    friend class NodeTypeBuilder;
    PlugBuilder(NodeTypeBuilder& owner, size_t index) : owner_(owner), index_(index) {}
    PlugSpec& spec();
    NodeTypeBuilder& owner_;
    size_t index_;
  };

  NodeTypeBuilder(std::string name, int version);

  void doc(std::string text);
  PlugBuilder input(std::string name, ValueType type, Value defaultValue);
  template <class T>
  PlugBuilder input(std::string name, T defaultValue) {
    return input(std::move(name), ValueTypeOf<T>::value, Value(std::move(defaultValue)));
  }
  PlugBuilder input(std::string name, const char* defaultValue) {
    return input(std::move(name), ValueType::String, Value(std::string(defaultValue)));
  }
  PlugBuilder objectInput(std::string name, std::string objectType);
  PlugBuilder output(std::string name, ValueType type);
  PlugBuilder objectOutput(std::string name, std::string objectType);
  void affects(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);
  void timeDependent(const std::vector<std::string>& outputs);
  // Outputs that depend on nothing (e.g. a version string or a fixed table): no input and not
  // the time. An output declared constant must not also be affected or time-dependent.
  void constant(const std::vector<std::string>& outputs);

  // The same through typed handles (plug.h): the value type comes from the handle's T, the
  // object type from O::kTypeName. The default converts to T (`t.input(Plugs::gain, 1)` is the
  // double 1.0; a string literal is a std::string).
  template <class T>
  PlugBuilder input(const Input<T>& plug, std::type_identity_t<T> defaultValue) {
    return input(std::string(plug.name), ValueTypeOf<T>::value, Value(std::move(defaultValue)));
  }
  template <class O>
  PlugBuilder objectInput(const ObjectInput<O>& plug) {
    return objectInput(std::string(plug.name), std::string(objectTypeNameOf<O>()));
  }
  template <class T>
  PlugBuilder output(const Output<T>& plug) {
    return output(std::string(plug.name), ValueTypeOf<T>::value);
  }
  template <class O>
  PlugBuilder objectOutput(const ObjectOutput<O>& plug) {
    return objectOutput(std::string(plug.name), std::string(objectTypeNameOf<O>()));
  }
  void affects(std::initializer_list<InputRef> inputs, std::initializer_list<OutputRef> outputs) {
    affects(names(inputs), names(outputs));
  }
  void timeDependent(std::initializer_list<OutputRef> outputs) { timeDependent(names(outputs)); }
  void constant(std::initializer_list<OutputRef> outputs) { constant(names(outputs)); }

  void migration(Migration migrate);
  void factory(std::function<std::unique_ptr<Node>()> make);

  // Validates the declaration and returns the finished type.
  std::shared_ptr<const NodeType> build();

 private:
  template <class Ref>
  static std::vector<std::string> names(std::initializer_list<Ref> plugs) {
    std::vector<std::string> out;
    out.reserve(plugs.size());
    for (const Ref& plug : plugs) out.emplace_back(plug.name);
    return out;
  }
  PlugBuilder add(PlugSpec spec);
  int requirePlug(const std::string& name, Direction direction) const;
  void checkOutputDependencies() const;
  std::string where(const std::string& plug) const;
  NodeType type_;
};

// Checks `value` against `spec` (type, range, choices, finiteness); throws GraphError with a
// message starting with `where` ("node 'a' plug 'x'"). Int values are accepted by double plugs
// and converted; the checked value is returned.
Value validatePlugValue(const PlugSpec& spec, Value value, const std::string& where);

}  // namespace furrow::graph
