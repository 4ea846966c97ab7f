// Typed set/get of plug values, and JSON text for any non-object plug.
#include "c_api_internal.h"

using namespace furrow;
using namespace furrow::capi;
using graph::Value;
using graph::ValueType;
using graph::ValueTypeOf;

namespace {

static_assert(sizeof(graph::Vec3) == 3 * sizeof(double), "vec3 arrays are handed out as packed doubles");
static_assert(sizeof(graph::Int) == sizeof(int64_t));

// WRONG_TYPE unless the plug is declared with `type` (int is also accepted by double plugs).
void requireDeclaredType(const ResolvedPlug& plug, ValueType type) {
  const ValueType declared = plug.spec->type;
  if (declared == type || (type == ValueType::Int && declared == ValueType::Double)) return;
  fail(FURROW_ERROR_WRONG_TYPE, "plug '" + plug.address + "' is " + typeNameOf(declared) + ", not " + typeNameOf(type));
}

void requireInput(const ResolvedPlug& plug) {
  if (plug.spec->direction != graph::Direction::In) {
    fail(FURROW_ERROR_INVALID_VALUE, "plug '" + plug.address + "' is an output; only inputs can be set");
  }
}

// Sets the input `plug` to make(); make runs after the plug checks.
template <class Make>
FurrowStatus setTyped(FurrowGraph* graph, const char* plug, ValueType type, Make&& make) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    const ResolvedPlug resolved = resolvePlug(g, plug);
    requireDeclaredType(resolved, type);
    requireInput(resolved);
    g.setValue(resolved.address, make());
  });
}

// Pulls `plug` and passes its value, which must be a T, to use().
template <class T, class Use>
FurrowStatus getTyped(FurrowGraph* graph, const char* plug, const void* out, Use&& use) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(out, "value");
    const ResolvedPlug resolved = resolvePlug(g, plug);
    constexpr ValueType type = ValueTypeOf<T>::value;
    requireDeclaredType(resolved, type);
    const Value& value = g.value(resolved.address);
    const T* typed = std::get_if<T>(&value);
    if (!typed) {
      fail(FURROW_ERROR_WRONG_TYPE,
           "plug '" + resolved.address + "' holds " + graph::describeValueType(value) + ", not " + typeNameOf(type));
    }
    use(*typed);
  });
}

template <class Vector>
Vector vectorFrom(const double* in) {
  requireArgument(in, "value");
  Vector v;
  for (int i = 0; i < v.size(); ++i) v[i] = in[i];
  return v;
}

template <class Vector>
void vectorTo(const Vector& v, double* out) {
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
}

template <class T>
std::vector<T> arrayFrom(const T* data, size_t count) {
  if (count > 0) requireArgument(data, "data");
  return count > 0 ? std::vector<T>(data, data + count) : std::vector<T>{};
}

// The plug, which must have a JSON form: anything but objects (FURROW_ERROR_WRONG_TYPE).
ResolvedPlug resolveJsonPlug(graph::Graph& g, const char* plug) {
  ResolvedPlug resolved = resolvePlug(g, plug);
  if (resolved.spec->type == ValueType::Object) {
    fail(FURROW_ERROR_WRONG_TYPE, "plug '" + resolved.address + "' holds objects, which have no JSON form");
  }
  return resolved;
}

}  // namespace

extern "C" {

FurrowStatus furrow_graph_set_bool(FurrowGraph* graph, const char* plug, int value) {
  return setTyped(graph, plug, ValueType::Bool, [&] { return Value(value != 0); });
}
FurrowStatus furrow_graph_get_bool(FurrowGraph* graph, const char* plug, int* value) {
  return getTyped<bool>(graph, plug, value, [&](bool v) { *value = v ? 1 : 0; });
}

FurrowStatus furrow_graph_set_int(FurrowGraph* graph, const char* plug, int64_t value) {
  return setTyped(graph, plug, ValueType::Int, [&] { return Value(graph::Int(value)); });
}
FurrowStatus furrow_graph_get_int(FurrowGraph* graph, const char* plug, int64_t* value) {
  return getTyped<graph::Int>(graph, plug, value, [&](graph::Int v) { *value = v; });
}

FurrowStatus furrow_graph_set_double(FurrowGraph* graph, const char* plug, double value) {
  return setTyped(graph, plug, ValueType::Double, [&] { return Value(value); });
}
FurrowStatus furrow_graph_get_double(FurrowGraph* graph, const char* plug, double* value) {
  return getTyped<double>(graph, plug, value, [&](double v) { *value = v; });
}

FurrowStatus furrow_graph_set_string(FurrowGraph* graph, const char* plug, const char* value) {
  return setTyped(graph, plug, ValueType::String, [&] {
    requireArgument(value, "value");
    return Value(std::string(value));
  });
}
FurrowStatus furrow_graph_get_string(FurrowGraph* graph, const char* plug, const char** value) {
  return getTyped<std::string>(graph, plug, value, [&](const std::string& v) { *value = v.c_str(); });
}

FurrowStatus furrow_graph_set_vec2(FurrowGraph* graph, const char* plug, const double value[2]) {
  return setTyped(graph, plug, ValueType::Vec2, [&] { return Value(vectorFrom<graph::Vec2>(value)); });
}
FurrowStatus furrow_graph_get_vec2(FurrowGraph* graph, const char* plug, double value[2]) {
  return getTyped<graph::Vec2>(graph, plug, value, [&](const graph::Vec2& v) { vectorTo(v, value); });
}
FurrowStatus furrow_graph_set_vec3(FurrowGraph* graph, const char* plug, const double value[3]) {
  return setTyped(graph, plug, ValueType::Vec3, [&] { return Value(vectorFrom<graph::Vec3>(value)); });
}
FurrowStatus furrow_graph_get_vec3(FurrowGraph* graph, const char* plug, double value[3]) {
  return getTyped<graph::Vec3>(graph, plug, value, [&](const graph::Vec3& v) { vectorTo(v, value); });
}
FurrowStatus furrow_graph_set_vec4(FurrowGraph* graph, const char* plug, const double value[4]) {
  return setTyped(graph, plug, ValueType::Vec4, [&] { return Value(vectorFrom<graph::Vec4>(value)); });
}
FurrowStatus furrow_graph_get_vec4(FurrowGraph* graph, const char* plug, double value[4]) {
  return getTyped<graph::Vec4>(graph, plug, value, [&](const graph::Vec4& v) { vectorTo(v, value); });
}

FurrowStatus furrow_graph_set_quat(FurrowGraph* graph, const char* plug, const double xyzw[4]) {
  return setTyped(graph, plug, ValueType::Quat, [&] {
    requireArgument(xyzw, "xyzw");
    return Value(graph::Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]));
  });
}
FurrowStatus furrow_graph_get_quat(FurrowGraph* graph, const char* plug, double xyzw[4]) {
  return getTyped<graph::Quat>(graph, plug, xyzw, [&](const graph::Quat& q) {
    xyzw[0] = q.x();
    xyzw[1] = q.y();
    xyzw[2] = q.z();
    xyzw[3] = q.w();
  });
}

FurrowStatus furrow_graph_set_mat4(FurrowGraph* graph, const char* plug, const double row_major[16]) {
  return setTyped(graph, plug, ValueType::Mat4, [&] {
    requireArgument(row_major, "row_major");
    graph::Mat4 m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = row_major[4 * r + c];
    return Value(m);
  });
}
FurrowStatus furrow_graph_get_mat4(FurrowGraph* graph, const char* plug, double row_major[16]) {
  return getTyped<graph::Mat4>(graph, plug, row_major, [&](const graph::Mat4& m) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) row_major[4 * r + c] = m(r, c);
  });
}

FurrowStatus furrow_graph_set_double_array(FurrowGraph* graph, const char* plug, const double* data, size_t count) {
  return setTyped(graph, plug, ValueType::DoubleArray, [&] { return Value(arrayFrom(data, count)); });
}
FurrowStatus furrow_graph_get_double_array(FurrowGraph* graph, const char* plug, const double** data, size_t* count) {
  return getTyped<std::vector<double>>(graph, plug, data, [&](const std::vector<double>& v) {
    requireArgument(count, "count");
    *data = v.data();
    *count = v.size();
  });
}

FurrowStatus furrow_graph_set_int_array(FurrowGraph* graph, const char* plug, const int64_t* data, size_t count) {
  return setTyped(graph, plug, ValueType::IntArray, [&] {
    const auto* ints = reinterpret_cast<const graph::Int*>(data);
    return Value(arrayFrom(ints, count));
  });
}
FurrowStatus furrow_graph_get_int_array(FurrowGraph* graph, const char* plug, const int64_t** data, size_t* count) {
  return getTyped<std::vector<graph::Int>>(graph, plug, data, [&](const std::vector<graph::Int>& v) {
    requireArgument(count, "count");
    *data = reinterpret_cast<const int64_t*>(v.data());
    *count = v.size();
  });
}

FurrowStatus furrow_graph_set_vec3_array(FurrowGraph* graph, const char* plug, const double* xyz, size_t count) {
  return setTyped(graph, plug, ValueType::Vec3Array, [&] {
    if (count > 0) requireArgument(xyz, "xyz");
    std::vector<graph::Vec3> points(count);
    for (size_t i = 0; i < count; ++i) points[i] = graph::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return Value(std::move(points));
  });
}
FurrowStatus furrow_graph_get_vec3_array(FurrowGraph* graph, const char* plug, const double** xyz, size_t* count) {
  return getTyped<std::vector<graph::Vec3>>(graph, plug, xyz, [&](const std::vector<graph::Vec3>& v) {
    requireArgument(count, "count");
    *xyz = v.empty() ? nullptr : v.front().data();
    *count = v.size();
  });
}

FurrowStatus furrow_graph_get_string_array_count(FurrowGraph* graph, const char* plug, size_t* count) {
  return getTyped<std::vector<std::string>>(graph, plug, count, [&](const std::vector<std::string>& v) { *count = v.size(); });
}
FurrowStatus furrow_graph_get_string_array_item(FurrowGraph* graph, const char* plug, size_t index, const char** value) {
  return getTyped<std::vector<std::string>>(graph, plug, value, [&](const std::vector<std::string>& v) {
    if (index >= v.size()) {
      fail(FURROW_ERROR_INVALID_ARGUMENT, "index " + std::to_string(index) + " out of range: plug '" + std::string(plug) +
                                              "' holds " + std::to_string(v.size()) + " strings");
    }
    *value = v[index].c_str();
  });
}

FurrowStatus furrow_graph_set_json(FurrowGraph* graph, const char* plug, const char* json) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(json, "json");
    const ResolvedPlug resolved = resolveJsonPlug(g, plug);
    requireInput(resolved);
    graph::Json parsed;
    try {
      parsed = graph::Json::parse(json);
    } catch (const graph::Json::parse_error& e) {
      fail(FURROW_ERROR_INVALID_VALUE, "plug '" + resolved.address + "': malformed JSON: " + e.what());
    }
    if (resolved.spec->type == ValueType::Json) {
      g.setValue(resolved.address, Value(std::move(parsed)));
    } else {
      g.setValue(resolved.address, graph::valueFromJson(parsed, resolved.spec->type));
    }
  });
}

FurrowStatus furrow_graph_get_json(FurrowGraph* graph, const char* plug, const char** json) {
  return guard(FURROW_ERROR_INVALID_VALUE, [&] {
    graph::Graph& g = graphOf(graph);
    requireArgument(json, "json");
    const ResolvedPlug resolved = resolveJsonPlug(g, plug);
    const Value& value = g.value(resolved.address);
    const auto* record = std::get_if<graph::Json>(&value);
    graph->text = record ? record->dump() : graph::valueToJson(value).dump();
    *json = graph->text.c_str();
  });
}

}  // extern "C"
