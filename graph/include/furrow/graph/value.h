#pragma once
// Plug values.
//
// A Value is one of a closed set of types (ValueType). Light values (numbers, strings, Eigen
// vectors and matrices, arrays of these, JSON records) are held by value. Heavy geometry
// (meshes, line sets, regions, skeletons, poses) is an Object held by shared_ptr<const>: it is
// immutable once published, so it passes from node to node without copies and may be read by
// several threads at once.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace furrow::graph {

// Base of every heavy, immutable geometry object. Subclasses give a stable type name, which
// object plugs use to type-check connections.
class Object {
 public:
  virtual ~Object() = default;
  virtual std::string_view typeName() const = 0;
  // One line for UIs and `furrow info` ("Mesh: 1360 vertices, 2484 triangles").
  virtual std::string summary() const { return std::string(typeName()); }
};
using ObjectPtr = std::shared_ptr<const Object>;

using Int = std::int64_t;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Quat = Eigen::Quaterniond;
using Mat4 = Eigen::Matrix4d;
using Json = nlohmann::json;

enum class ValueType {
  Bool,
  Int,
  Double,
  String,
  Vec2,
  Vec3,
  Vec4,
  Quat,
  Mat4,
  IntArray,
  DoubleArray,
  StringArray,
  Vec2Array,
  Vec3Array,
  QuatArray,
  Mat4Array,
  Json,    // a structured record authored in the rig (e.g. a list of wrinkle lines)
  Object,  // a heavy immutable object; the plug also names the object type
};

// The alternatives are in ValueType order, after std::monostate (no value).
using Value = std::variant<std::monostate, bool, Int, double, std::string, Vec2, Vec3, Vec4, Quat, Mat4, std::vector<Int>,
                           std::vector<double>, std::vector<std::string>, std::vector<Vec2>, std::vector<Vec3>, std::vector<Quat>,
                           std::vector<Mat4>, Json, ObjectPtr>;

// C++ type → ValueType, for typed reads and declarations.
template <class T>
struct ValueTypeOf;
#define FURROW_VALUE_TYPE(T, E)                      \
  template <>                                        \
  struct ValueTypeOf<T> {                            \
    static constexpr ValueType value = ValueType::E; \
  };
FURROW_VALUE_TYPE(bool, Bool)
FURROW_VALUE_TYPE(Int, Int)
FURROW_VALUE_TYPE(double, Double)
FURROW_VALUE_TYPE(std::string, String)
FURROW_VALUE_TYPE(Vec2, Vec2)
FURROW_VALUE_TYPE(Vec3, Vec3)
FURROW_VALUE_TYPE(Vec4, Vec4)
FURROW_VALUE_TYPE(Quat, Quat)
FURROW_VALUE_TYPE(Mat4, Mat4)
FURROW_VALUE_TYPE(std::vector<Int>, IntArray)
FURROW_VALUE_TYPE(std::vector<double>, DoubleArray)
FURROW_VALUE_TYPE(std::vector<std::string>, StringArray)
FURROW_VALUE_TYPE(std::vector<Vec2>, Vec2Array)
FURROW_VALUE_TYPE(std::vector<Vec3>, Vec3Array)
FURROW_VALUE_TYPE(std::vector<Quat>, QuatArray)
FURROW_VALUE_TYPE(std::vector<Mat4>, Mat4Array)
FURROW_VALUE_TYPE(Json, Json)
FURROW_VALUE_TYPE(ObjectPtr, Object)
#undef FURROW_VALUE_TYPE

// "double", "vec3[]", "object", ...: the names used in rig files, docs and error messages.
std::string_view valueTypeName(ValueType type);
// Inverse of valueTypeName; throws GraphError for an unknown name.
ValueType valueTypeFromName(std::string_view name);

// The type a value holds; false for std::monostate.
bool valueHasType(const Value& value, ValueType type);
bool isEmpty(const Value& value);
// "double", "object Mesh", "none".
std::string describeValueType(const Value& value);

// JSON form of a value as written in rig files. Vectors are arrays, quaternions [x, y, z, w]
// (glTF order), 4x4 matrices an array of 4 rows. Objects have no JSON form (throws GraphError).
Json valueToJson(const Value& value);
// Parses the JSON form for `type`; throws GraphError saying what was expected and what was found.
// Integral JSON numbers are accepted for double-valued types.
Value valueFromJson(const Json& json, ValueType type);

// Exact equality (bit-for-bit for floating point; objects by identity).
bool valuesEqual(const Value& a, const Value& b);

}  // namespace furrow::graph
