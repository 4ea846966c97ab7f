#pragma once
// Typed plug handles: a plug's name and C++ type, declared once per node type.
//
// A handle is a constexpr name with the plug's direction and type in its C++ type:
//
//     struct Plugs {
//       static constexpr Input<double> x{"x"};                      // a double input
//       static constexpr Output<double> out{"out"};                 // a double output
//       static constexpr ObjectInput<MeshObject> mesh{"mesh"};      // an object input of MeshObject::kTypeName
//       static constexpr ObjectOutput<MergedMeshObject> merged{"merged"};
//     };
//
// The same handle is then used in declare (NodeTypeBuilder::input / output / objectInput /
// objectOutput / affects / timeDependent / constant) and in compute (ComputeContext::get / set /
// previous / isRequested), so a plug's name is typed once: a misspelt handle, a value of the
// wrong type, an output given to affects() as an input, all fail to compile instead of failing
// at registration or at the first compute. Declaring and reading through handles is exactly
// declaring and reading by name (the handle API forwards to the string API, which hosts, rig
// files and plugins built against older SDKs still use): the node type is the same.
//
// Input<T> and Output<T> take T among the Value alternatives (value.h) other than ObjectPtr:
// bool, Int, double, std::string, Vec2..Mat4, their std::vector arrays, Json. ObjectInput<O> and
// ObjectOutput<O> take an Object subclass with `static constexpr std::string_view kTypeName`
// (the plug's object type), or Object itself for a plug that accepts any object. O may be
// incomplete where the handle is declared (a node's header); it must be complete where the
// handle is declared on a builder or read in a compute.
#include "furrow/graph/value.h"

#include <concepts>
#include <string_view>
#include <type_traits>

namespace furrow::graph {

// A C++ type a value plug can hold: a Value alternative with a ValueType, objects excluded.
template <class T>
concept PlugValue = requires {
  ValueTypeOf<T>::value;
}
&&!std::same_as<T, ObjectPtr>;

template <PlugValue T>
struct Input {
  std::string_view name;
};

template <PlugValue T>
struct Output {
  std::string_view name;
};

template <class O>
struct ObjectInput {
  std::string_view name;
};

template <class O>
struct ObjectOutput {
  std::string_view name;
};

// The object type name a plug of object class O declares: O::kTypeName, or "" (any object) for
// Object itself. O must be complete.
template <class O>
constexpr std::string_view objectTypeNameOf() {
  static_assert(std::is_base_of_v<Object, O>, "object plug handles take an Object subclass");
  if constexpr (std::is_same_v<O, Object>) {
    return {};
  } else {
    return O::kTypeName;
  }
}

namespace detail {
template <class H>
struct IsInputHandle : std::false_type {};
template <class T>
struct IsInputHandle<Input<T>> : std::true_type {};
template <class O>
struct IsInputHandle<ObjectInput<O>> : std::true_type {};
template <class H>
struct IsOutputHandle : std::false_type {};
template <class T>
struct IsOutputHandle<Output<T>> : std::true_type {};
template <class O>
struct IsOutputHandle<ObjectOutput<O>> : std::true_type {};
}  // namespace detail

template <class H>
concept InputHandle = detail::IsInputHandle<std::remove_cvref_t<H>>::value;
template <class H>
concept OutputHandle = detail::IsOutputHandle<std::remove_cvref_t<H>>::value;

// Any input handle, or any output handle, by name only: what the dependency declarations
// (affects, timeDependent, constant) and isRequested take. Constructible from handles only, so
// a string literal still selects the string overloads, and an output in an inputs list (or the
// reverse) does not compile.
struct InputRef {
  template <InputHandle H>
  constexpr InputRef(const H& handle) : name(handle.name) {}  // NOLINT: implicit by design
  std::string_view name;
};

struct OutputRef {
  template <OutputHandle H>
  constexpr OutputRef(const H& handle) : name(handle.name) {}  // NOLINT: implicit by design
  std::string_view name;
};

}  // namespace furrow::graph
