#include "furrow/graph/value.h"

#include "furrow/graph/errors.h"

#include <array>
#include <cstring>

namespace furrow::graph {
namespace {

constexpr std::array<std::string_view, 18> kTypeNames = {"bool",   "int",    "double", "string", "vec2",     "vec3",
                                                         "vec4",   "quat",   "mat4",   "int[]",  "double[]", "string[]",
                                                         "vec2[]", "vec3[]", "quat[]", "mat4[]", "json",     "object"};

std::string jsonKind(const Json& json) { return json.type_name(); }

[[noreturn]] void expected(std::string_view what, const Json& json) {
  throw GraphError("expected " + std::string(what) + ", found " + jsonKind(json) + " " + json.dump().substr(0, 60));
}

double numberFromJson(const Json& json) {
  if (!json.is_number()) expected("a number", json);
  return json.get<double>();
}

template <int N>
Eigen::Matrix<double, N, 1> vectorFromJson(const Json& json) {
  if (!json.is_array() || json.size() != N) expected("an array of " + std::to_string(N) + " numbers", json);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = numberFromJson(json[i]);
  return v;
}

Quat quatFromJson(const Json& json) {
  const Vec4 xyzw = vectorFromJson<4>(json);
  return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

Mat4 matrixFromJson(const Json& json) {
  if (!json.is_array() || json.size() != 4) expected("an array of 4 rows of 4 numbers", json);
  Mat4 m;
  for (int r = 0; r < 4; ++r) m.row(r) = vectorFromJson<4>(json[r]).transpose();
  return m;
}

template <class T, class Parse>
std::vector<T> arrayFromJson(const Json& json, Parse parse) {
  if (!json.is_array()) expected("an array", json);
  std::vector<T> out;
  out.reserve(json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    try {
      out.push_back(parse(json[i]));
    } catch (const GraphError& e) { throw GraphError("element " + std::to_string(i) + ": " + e.what()); }
  }
  return out;
}

Int intFromJson(const Json& json) {
  if (!json.is_number_integer()) expected("an integer", json);
  return json.get<Int>();
}

std::string stringFromJson(const Json& json) {
  if (!json.is_string()) expected("a string", json);
  return json.get<std::string>();
}

template <class V>
Json vectorToJson(const V& v) {
  Json out = Json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}
Json quatToJson(const Quat& q) { return Json::array({q.x(), q.y(), q.z(), q.w()}); }
Json matrixToJson(const Mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) rows.push_back(vectorToJson(Vec4(m.row(r).transpose())));
  return rows;
}

template <class T, class F>
Json arrayToJson(const std::vector<T>& values, F convert) {
  Json out = Json::array();
  for (const T& v : values) out.push_back(convert(v));
  return out;
}

template <class A>
bool bitsEqual(const A& a, const A& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

}  // namespace

RigLoadError::RigLoadError(std::vector<std::string> list)
    : std::runtime_error([&] {
        std::string joined;
        for (const auto& p : list) joined += (joined.empty() ? "" : "\n") + p;
        return joined;
      }()),
      problems(std::move(list)) {}

std::string_view valueTypeName(ValueType type) { return kTypeNames[static_cast<size_t>(type)]; }

ValueType valueTypeFromName(std::string_view name) {
  for (size_t i = 0; i < kTypeNames.size(); ++i) {
    if (kTypeNames[i] == name) return static_cast<ValueType>(i);
  }
  throw GraphError("unknown value type '" + std::string(name) + "'");
}

bool isEmpty(const Value& value) { return value.index() == 0; }

bool valueHasType(const Value& value, ValueType type) { return value.index() == static_cast<size_t>(type) + 1; }

std::string describeValueType(const Value& value) {
  if (isEmpty(value)) return "no value";
  const auto type = static_cast<ValueType>(value.index() - 1);
  if (type == ValueType::Object) {
    const auto& object = std::get<ObjectPtr>(value);
    return object ? "object " + std::string(object->typeName()) : "an empty object";
  }
  return std::string(valueTypeName(type));
}

Json valueToJson(const Value& value) {
  return std::visit(
      [](const auto& v) -> Json {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return nullptr;
        } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, Int> || std::is_same_v<T, double> ||
                             std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<Int>> ||
                             std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>> ||
                             std::is_same_v<T, Json>) {
          return Json(v);
        } else if constexpr (std::is_same_v<T, Vec2> || std::is_same_v<T, Vec3> || std::is_same_v<T, Vec4>) {
          return vectorToJson(v);
        } else if constexpr (std::is_same_v<T, Quat>) {
          return quatToJson(v);
        } else if constexpr (std::is_same_v<T, Mat4>) {
          return matrixToJson(v);
        } else if constexpr (std::is_same_v<T, std::vector<Vec2>> || std::is_same_v<T, std::vector<Vec3>>) {
          return arrayToJson(v, [](const auto& e) { return vectorToJson(e); });
        } else if constexpr (std::is_same_v<T, std::vector<Quat>>) {
          return arrayToJson(v, quatToJson);
        } else if constexpr (std::is_same_v<T, std::vector<Mat4>>) {
          return arrayToJson(v, matrixToJson);
        } else {
          throw GraphError("object values have no JSON form; connect them instead");
        }
      },
      value);
}

Value valueFromJson(const Json& json, ValueType type) {
  switch (type) {
    case ValueType::Bool:
      if (!json.is_boolean()) expected("true or false", json);
      return json.get<bool>();
    case ValueType::Int:
      return intFromJson(json);
    case ValueType::Double:
      return numberFromJson(json);
    case ValueType::String:
      return stringFromJson(json);
    case ValueType::Vec2:
      return Vec2(vectorFromJson<2>(json));
    case ValueType::Vec3:
      return Vec3(vectorFromJson<3>(json));
    case ValueType::Vec4:
      return Vec4(vectorFromJson<4>(json));
    case ValueType::Quat:
      return quatFromJson(json);
    case ValueType::Mat4:
      return matrixFromJson(json);
    case ValueType::IntArray:
      return arrayFromJson<Int>(json, intFromJson);
    case ValueType::DoubleArray:
      return arrayFromJson<double>(json, numberFromJson);
    case ValueType::StringArray:
      return arrayFromJson<std::string>(json, stringFromJson);
    case ValueType::Vec2Array:
      return arrayFromJson<Vec2>(json, [](const Json& j) { return Vec2(vectorFromJson<2>(j)); });
    case ValueType::Vec3Array:
      return arrayFromJson<Vec3>(json, [](const Json& j) { return Vec3(vectorFromJson<3>(j)); });
    case ValueType::QuatArray:
      return arrayFromJson<Quat>(json, quatFromJson);
    case ValueType::Mat4Array:
      return arrayFromJson<Mat4>(json, matrixFromJson);
    case ValueType::Json:
      return json;
    case ValueType::Object:
      break;
  }
  throw GraphError("object plugs cannot be given values in a rig file; connect them");
}

bool valuesEqual(const Value& a, const Value& b) {
  if (a.index() != b.index()) return false;
  return std::visit(
      [&](const auto& x) -> bool {
        using T = std::decay_t<decltype(x)>;
        const T& y = std::get<T>(b);
        if constexpr (std::is_same_v<T, std::monostate>) {
          return true;
        } else if constexpr (std::is_same_v<T, double>) {
          return std::memcmp(&x, &y, sizeof(double)) == 0;
        } else if constexpr (std::is_same_v<T, Vec2> || std::is_same_v<T, Vec3> || std::is_same_v<T, Vec4> ||
                             std::is_same_v<T, Mat4>) {
          return bitsEqual(x, y);
        } else if constexpr (std::is_same_v<T, Quat>) {
          return bitsEqual(x.coeffs(), y.coeffs());
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
        } else if constexpr (std::is_same_v<T, std::vector<Vec2>> || std::is_same_v<T, std::vector<Vec3>> ||
                             std::is_same_v<T, std::vector<Mat4>>) {
          if (x.size() != y.size()) return false;
          for (size_t i = 0; i < x.size(); ++i)
            if (!bitsEqual(x[i], y[i])) return false;
          return true;
        } else if constexpr (std::is_same_v<T, std::vector<Quat>>) {
          if (x.size() != y.size()) return false;
          for (size_t i = 0; i < x.size(); ++i) {
            if (!bitsEqual(x[i].coeffs(), y[i].coeffs())) return false;
          }
          return true;
        } else {
          return x == y;
        }
      },
      a);
}

}  // namespace furrow::graph
