#include "conversions.h"

#include "mesh_bindings.h"

#include <furrow/graph/errors.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>  // std::vector<std::string> (string-array plugs) to a list

#include <cmath>
#include <cstring>
#include <optional>

namespace furrow::python {

namespace {

using graph::GraphError;
using graph::ValueType;

std::string pythonTypeName(py::handle object) { return Py_TYPE(object.ptr())->tp_name; }

[[noreturn]] void refuse(const std::string& where, const graph::PlugSpec& spec, py::handle object,
                         const std::string& detail = "") {
  throw GraphError(where + ": expected " + std::string(graph::valueTypeName(spec.type)) + ", got " + pythonTypeName(object) +
                   (detail.empty() ? "" : " (" + detail + ")"));
}

// The dtype kind of a numpy scalar or 0-d array ('b', 'i', 'u', 'f', ...), or 0 for anything else.
char numpyScalarKind(py::handle object) {
  if (!py::hasattr(object, "dtype") || !py::hasattr(object, "ndim")) return 0;
  if (object.attr("ndim").cast<int>() != 0) return 0;
  return object.attr("dtype").attr("kind").cast<char>();
}

bool isBool(py::handle object) { return PyBool_Check(object.ptr()) || numpyScalarKind(object) == 'b'; }

bool isInteger(py::handle object) {
  if (PyBool_Check(object.ptr())) return false;
  if (PyLong_Check(object.ptr())) return true;
  const char kind = numpyScalarKind(object);
  return kind == 'i' || kind == 'u';
}

bool isReal(py::handle object) { return PyFloat_Check(object.ptr()) || isInteger(object) || numpyScalarKind(object) == 'f'; }

// `object` as a numpy array of numbers (kinds 'f', 'i', 'u'; only 'i'/'u' if integersOnly), or
// nullopt. Strings, bytes, dicts and bools are never arrays here; [] is an empty array of any kind.
// (A default py::array is an empty float64 array, not a null handle: hence the optional.)
std::optional<py::array> numericArray(py::handle object, bool integersOnly) {
  if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object) || py::isinstance<py::dict>(object) || isBool(object))
    return std::nullopt;
  py::array array = py::array::ensure(object);
  if (!array.ptr()) return std::nullopt;
  if (array.size() == 0) return array;
  const char kind = array.dtype().kind();
  const bool integral = kind == 'i' || kind == 'u';
  if (integersOnly ? !integral : !(integral || kind == 'f')) return std::nullopt;
  return array;
}

// A shape as Python writes it: (3,), (4, 4), (n, 3).
std::string shapeText(const std::vector<std::string>& dims) {
  std::string out = "(";
  for (size_t i = 0; i < dims.size(); ++i) out += (i ? ", " : "") + dims[i];
  return out + (dims.size() == 1 ? ",)" : ")");
}

// The numbers of `object` as doubles with the given trailing shape (rows = -1: any count).
std::vector<double> doubles(py::handle object, const graph::PlugSpec& spec, const std::string& where,
                            std::vector<py::ssize_t> shape, py::ssize_t* rows = nullptr) {
  const auto array = numericArray(object, false);
  if (!array) refuse(where, spec, object);
  if (rows && array->size() == 0) {
    *rows = 0;
    return {};
  }
  auto cast = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(*array);
  std::vector<std::string> expected;
  if (rows) expected.push_back("n");
  for (auto d : shape) expected.push_back(std::to_string(d));
  const size_t lead = rows ? 1 : 0;
  bool ok = static_cast<size_t>(cast.ndim()) == shape.size() + lead;
  for (size_t i = 0; ok && i < shape.size(); ++i) ok = cast.shape(i + lead) == shape[i];
  if (!ok) {
    std::vector<std::string> got;
    for (py::ssize_t i = 0; i < cast.ndim(); ++i) got.push_back(std::to_string(cast.shape(i)));
    refuse(where, spec, object, "shape " + shapeText(got) + ", need " + shapeText(expected));
  }
  if (rows) *rows = cast.shape(0);
  return std::vector<double>(cast.data(), cast.data() + cast.size());
}

template <class Vec>
std::vector<Vec> vectors(py::handle object, const graph::PlugSpec& spec, const std::string& where) {
  py::ssize_t rows = 0;
  const auto flat = doubles(object, spec, where, {Vec::RowsAtCompileTime}, &rows);
  std::vector<Vec> out(static_cast<size_t>(rows));
  for (py::ssize_t r = 0; r < rows; ++r) out[r] = Eigen::Map<const Vec>(flat.data() + r * Vec::RowsAtCompileTime);
  return out;
}

graph::Quat quatFromXyzw(const double* q) { return graph::Quat(q[3], q[0], q[1], q[2]); }

graph::Mat4 matFromRowMajor(const double* m) { return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m); }

py::array_t<double> numpyCopy(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<double> array(shape);
  std::memcpy(array.mutable_data(), data, sizeof(double) * static_cast<size_t>(array.size()));
  return array;
}

void rowMajor(const graph::Mat4& m, double* out) {
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> target(out);
  target = m;
}

}  // namespace

py::object jsonToPython(const graph::Json& json) {
  switch (json.type()) {
    case graph::Json::value_t::null:
      return py::none();
    case graph::Json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case graph::Json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case graph::Json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case graph::Json::value_t::number_float:
      return py::float_(json.get<double>());
    case graph::Json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case graph::Json::value_t::array: {
      py::list list;
      for (const auto& item : json) list.append(jsonToPython(item));
      return list;
    }
    case graph::Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : json.items()) dict[py::str(key)] = jsonToPython(item);
      return dict;
    }
    default:
      throw GraphError("JSON value of unsupported kind (binary or discarded)");
  }
}

graph::Json jsonFromPython(py::handle object, const std::string& where) {
  if (object.is_none()) return nullptr;
  if (isBool(object)) return object.cast<bool>();
  if (isInteger(object)) {
    py::object integer = py::reinterpret_steal<py::object>(PyNumber_Index(object.ptr()));
    if (!integer) throw py::error_already_set();
    int overflow = 0;
    const long long value = PyLong_AsLongLongAndOverflow(integer.ptr(), &overflow);
    if (overflow == 0) return static_cast<std::int64_t>(value);
    const unsigned long long big = PyLong_AsUnsignedLongLong(integer.ptr());
    if (PyErr_Occurred()) {
      PyErr_Clear();
      throw GraphError(where + ": integer " + py::str(integer).cast<std::string>() + " does not fit 64 bits");
    }
    return static_cast<std::uint64_t>(big);
  }
  if (isReal(object)) {
    const double value = object.cast<double>();
    if (!std::isfinite(value))
      throw GraphError(where + ": " + py::repr(object).cast<std::string>() + " has no JSON form (not finite)");
    return value;
  }
  if (py::isinstance<py::str>(object)) return object.cast<std::string>();
  if (py::isinstance<py::dict>(object)) {
    graph::Json out = graph::Json::object();
    for (auto [key, item] : py::reinterpret_borrow<py::dict>(object)) {
      if (!py::isinstance<py::str>(key))
        throw GraphError(where + ": dict key " + py::repr(key).cast<std::string>() + " is not a string");
      const auto name = key.cast<std::string>();
      out[name] = jsonFromPython(item, where + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::array>(object)) return jsonFromPython(object.attr("tolist")(), where);
  if (py::isinstance<py::list>(object) || py::isinstance<py::tuple>(object)) {
    graph::Json out = graph::Json::array();
    size_t index = 0;
    for (auto item : object) out.push_back(jsonFromPython(item, where + "[" + std::to_string(index++) + "]"));
    return out;
  }
  throw GraphError(where + ": " + pythonTypeName(object) + " has no JSON form");
}

graph::Value valueFromPython(py::handle object, const graph::PlugSpec& spec, const std::string& where) {
  switch (spec.type) {
    case ValueType::Bool:
      if (!isBool(object)) refuse(where, spec, object);
      return object.cast<bool>();
    case ValueType::Int: {
      if (!isInteger(object)) refuse(where, spec, object);
      const auto json = jsonFromPython(object, where);
      if (!json.is_number_integer()) refuse(where, spec, object, "out of the int64 range");
      return json.get<graph::Int>();
    }
    case ValueType::Double:
      if (!isReal(object)) refuse(where, spec, object);
      return object.cast<double>();
    case ValueType::String:
      if (py::isinstance<py::str>(object)) return object.cast<std::string>();
      if (spec.isPath && py::hasattr(object, "__fspath__"))
        return py::module_::import("os").attr("fspath")(object).cast<std::string>();
      refuse(where, spec, object);
    case ValueType::Vec2:
      return graph::Vec2(Eigen::Map<const graph::Vec2>(doubles(object, spec, where, {2}).data()));
    case ValueType::Vec3:
      return graph::Vec3(Eigen::Map<const graph::Vec3>(doubles(object, spec, where, {3}).data()));
    case ValueType::Vec4:
      return graph::Vec4(Eigen::Map<const graph::Vec4>(doubles(object, spec, where, {4}).data()));
    case ValueType::Quat:
      return quatFromXyzw(doubles(object, spec, where, {4}).data());
    case ValueType::Mat4:
      return matFromRowMajor(doubles(object, spec, where, {4, 4}).data());
    case ValueType::IntArray: {
      const auto array = numericArray(object, true);
      if (!array || (array->size() > 0 && array->ndim() != 1)) refuse(where, spec, object, "need a 1-D integer array");
      auto cast = py::array_t<graph::Int, py::array::c_style | py::array::forcecast>::ensure(*array);
      return std::vector<graph::Int>(cast.data(), cast.data() + cast.size());
    }
    case ValueType::DoubleArray: {
      const auto array = numericArray(object, false);
      if (!array || (array->size() > 0 && array->ndim() != 1)) refuse(where, spec, object, "need a 1-D number array");
      auto cast = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(*array);
      return std::vector<double>(cast.data(), cast.data() + cast.size());
    }
    case ValueType::StringArray: {
      if (py::isinstance<py::str>(object) || !py::isinstance<py::sequence>(object)) refuse(where, spec, object);
      std::vector<std::string> out;
      for (auto item : object) {
        if (!py::isinstance<py::str>(item)) refuse(where, spec, object, "element of type " + pythonTypeName(item));
        out.push_back(item.cast<std::string>());
      }
      return out;
    }
    case ValueType::Vec2Array:
      return vectors<graph::Vec2>(object, spec, where);
    case ValueType::Vec3Array:
      return vectors<graph::Vec3>(object, spec, where);
    case ValueType::QuatArray: {
      const auto raw = vectors<graph::Vec4>(object, spec, where);
      std::vector<graph::Quat> out;
      for (const auto& q : raw) out.push_back(quatFromXyzw(q.data()));
      return out;
    }
    case ValueType::Mat4Array: {
      py::ssize_t rows = 0;
      const auto flat = doubles(object, spec, where, {4, 4}, &rows);
      std::vector<graph::Mat4> out;
      for (py::ssize_t r = 0; r < rows; ++r) out.push_back(matFromRowMajor(flat.data() + 16 * r));
      return out;
    }
    case ValueType::Json:
      return jsonFromPython(object, where);
    case ValueType::Object:
      if (object.is_none()) return graph::ObjectPtr();
      if (auto ptr = objectFromPython(object)) return *ptr;
      refuse(where, spec, object, "need a furrow.Object");
  }
  refuse(where, spec, object);
}

py::object valueToPython(const graph::Value& value) {
  return std::visit(
      [](const auto& v) -> py::object {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) return py::none();
        else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, graph::Int> || std::is_same_v<T, double> ||
                           std::is_same_v<T, std::string>)
          return py::cast(v);
        else if constexpr (std::is_same_v<T, graph::Vec2> || std::is_same_v<T, graph::Vec3> || std::is_same_v<T, graph::Vec4>)
          return numpyCopy(v.data(), {T::RowsAtCompileTime});
        else if constexpr (std::is_same_v<T, graph::Quat>) return numpyCopy(v.coeffs().data(), {4});
        else if constexpr (std::is_same_v<T, graph::Mat4>) {
          py::array_t<double> out({4, 4});
          rowMajor(v, out.mutable_data());
          return out;
        } else if constexpr (std::is_same_v<T, std::vector<graph::Int>>) {
          py::array_t<graph::Int> out(static_cast<py::ssize_t>(v.size()));
          if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), sizeof(graph::Int) * v.size());
          return out;
        } else if constexpr (std::is_same_v<T, std::vector<double>>)
          return numpyCopy(v.data(), {static_cast<py::ssize_t>(v.size())});
        else if constexpr (std::is_same_v<T, std::vector<std::string>>) return py::cast(v);
        else if constexpr (std::is_same_v<T, std::vector<graph::Vec2>> || std::is_same_v<T, std::vector<graph::Vec3>>) {
          constexpr int k = T::value_type::RowsAtCompileTime;
          py::array_t<double> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(k)});
          double* data = out.mutable_data();
          for (size_t i = 0; i < v.size(); ++i)
            for (int c = 0; c < k; ++c) data[i * k + c] = v[i][c];
          return out;
        } else if constexpr (std::is_same_v<T, std::vector<graph::Quat>>) {
          py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t(4)});
          double* data = out.mutable_data();
          for (size_t i = 0; i < v.size(); ++i)
            for (int c = 0; c < 4; ++c) data[i * 4 + c] = v[i].coeffs()[c];
          return out;
        } else if constexpr (std::is_same_v<T, std::vector<graph::Mat4>>) {
          py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t(4), py::ssize_t(4)});
          for (size_t i = 0; i < v.size(); ++i) rowMajor(v[i], out.mutable_data() + 16 * i);
          return out;
        } else if constexpr (std::is_same_v<T, graph::Json>) return jsonToPython(v);
        else if constexpr (std::is_same_v<T, graph::ObjectPtr>) return objectToPython(v);
      },
      value);
}

}  // namespace furrow::python
