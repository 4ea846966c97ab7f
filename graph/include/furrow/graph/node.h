#pragma once
// Nodes and their compute.
//
// A Node subclass implements one node type: a static `declare(NodeTypeBuilder&)` and a const
// `compute(ComputeContext&)`. Compute is const and reads its inputs through the context, which
// gives no way to write them: authored state (input values, connections) belongs to the graph
// and its editing thread; compute only produces evaluated state (outputs). Node objects hold no
// mutable state, so one node is never a data race.
//
// Compute is called when a dirty output of the node is read. It must set that output
// (ctx.requested()) and may set any other output it computes on the way (cheaper than asking
// twice); outputs it sets become clean. Throwing puts the node in an error state: the error
// (with node and plug named) is what reads of that output and of everything downstream return,
// until an edit upstream dirties it again. Values set before the throw are discarded.
#include "furrow/graph/errors.h"
#include "furrow/graph/node_type.h"
#include "furrow/graph/plug.h"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace furrow::graph {

class ComputeContext;

// Evaluation context: the time at which the graph is evaluated.
struct EvaluationContext {
  double time = 0.0;   // seconds
  double frame = 0.0;  // frames; hosts keep time = frame / fps
  double fps = 24.0;

  // The context at `frame`, with time = frame / fps.
  static EvaluationContext atFrame(double frame, double fps = 24.0) { return {frame / fps, frame, fps}; }
};

class Node {
 public:
  virtual ~Node() = default;
  virtual void compute(ComputeContext& context) const = 0;
};

// What a compute sees. Created by the graph for one compute call; not to be stored.
class ComputeContext {
 public:
  virtual ~ComputeContext() = default;
  // Name of the node being computed, and of the output that was asked for.
  virtual const std::string& nodeName() const = 0;
  virtual const std::string& requested() const = 0;
  bool isRequested(std::string_view output) const { return requested() == output; }

  // The value of an input: its connection's source (pulled, computing it if dirty) or else its
  // authored value. Throws ComputeError if the upstream compute fails.
  virtual const Value& input(std::string_view name) = 0;
  // Sets an output; the type is checked (GraphError on mismatch, reported as this node's error).
  virtual void set(std::string_view output, Value value) = 0;
  // The output's last computed value, even if stale (empty if none): a warm start, never a
  // result. With the same sequence of edits and reads it is the same, so results stay
  // deterministic.
  virtual const Value& previous(std::string_view output) const = 0;
  virtual const EvaluationContext& context() const = 0;
  // A path authored in the rig, made absolute relative to the rig file's folder.
  virtual std::filesystem::path resolvePath(const std::string& path) const = 0;
  // A non-fatal note (e.g. "depth limit active"), kept on the node until its next compute.
  virtual void warn(std::string message) = 0;

  // Typed reads. Throw GraphError if the input holds another type.
  template <class T>
  const T& get(std::string_view name) {
    const Value& v = input(name);
    if (const T* typed = std::get_if<T>(&v)) return *typed;
    throw GraphError(where(name) + ": expected " + std::string(valueTypeName(ValueTypeOf<T>::value)) + ", holds " +
                     describeValueType(v));
  }
  // An object input cast to its concrete type; throws if it is empty or of another type.
  template <class T>
  std::shared_ptr<const T> getObject(std::string_view name) {
    const ObjectPtr& object = get<ObjectPtr>(name);
    if (!object) throw GraphError(where(name) + ": no object connected");
    return cast<T>(object, name);
  }

  // The same through typed handles (plug.h). get(Input<T>) is get<T>(name); get(ObjectInput<O>)
  // is getObject<O>(name): never null. getOptional(ObjectInput<O>) is null when nothing is
  // connected (an optional object input) and throws only for another object type.
  template <class T>
  const T& get(const Input<T>& plug) {
    return get<T>(plug.name);
  }
  template <class O>
  std::shared_ptr<const O> get(const ObjectInput<O>& plug) {
    return getObject<O>(plug.name);
  }
  template <class O>
  std::shared_ptr<const O> getOptional(const ObjectInput<O>& plug) {
    const ObjectPtr& object = get<ObjectPtr>(plug.name);
    return object ? cast<O>(object, plug.name) : nullptr;
  }
  // set(Output<T>, value) takes a T (or what converts to one); set(ObjectOutput<O>, object) a
  // shared_ptr to O (or to a subclass).
  template <class T>
  void set(const Output<T>& plug, std::type_identity_t<T> value) {
    set(plug.name, Value(std::move(value)));
  }
  template <class O>
  void set(const ObjectOutput<O>& plug, std::type_identity_t<std::shared_ptr<const O>> object) {
    set(plug.name, Value(ObjectPtr(std::move(object))));
  }
  // The output's last value (see previous(name)), typed: null if there is none or it holds
  // another type. The object form is a second owner of the object while it is held.
  template <class T>
  const T* previous(const Output<T>& plug) const {
    return std::get_if<T>(&previous(plug.name));
  }
  template <class O>
  std::shared_ptr<const O> previous(const ObjectOutput<O>& plug) const {
    const auto* object = std::get_if<ObjectPtr>(&previous(plug.name));
    return object ? std::dynamic_pointer_cast<const O>(*object) : nullptr;
  }
  bool isRequested(OutputRef output) const { return requested() == output.name; }

 protected:
  std::string where(std::string_view plug) const { return "node '" + nodeName() + "' plug '" + std::string(plug) + "'"; }

 private:
  // A non-null object of input `name` as a T; throws if it is of another type.
  template <class T>
  std::shared_ptr<const T> cast(const ObjectPtr& object, std::string_view name) const {
    auto typed = std::dynamic_pointer_cast<const T>(object);
    if (!typed) {
      throw GraphError(where(name) + ": holds a " + std::string(object->typeName()) + " object, not the expected type");
    }
    return typed;
  }
};

}  // namespace furrow::graph
