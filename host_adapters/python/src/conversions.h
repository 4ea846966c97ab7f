#pragma once
// Python <-> furrow::graph::Value.
//
// Python -> Value is driven by the plug's declared type (PlugSpec), so a Python value means
// exactly one thing: 3 for a double plug is 3.0, [1, 2, 3] for a vec3 plug is a Vec3, for an
// int[] plug an IntArray. Nothing is truncated silently: 2.5 for an int plug, a (4,) array for a
// vec3 plug or a float array for an int[] plug is a GraphError naming the plug.
//
// Value -> Python gives copies for everything light: bool/int/float/str; vecN, quat ([x, y, z, w],
// glTF order) and mat4 (row-major, 4 x 4) as float64 numpy arrays; numeric arrays as numpy arrays
// of shape (n,), (n, k) or (n, 4, 4); string arrays as lists; Json as dict/list/str/float/int/
// bool/None (object keys sorted, as the rig file has them); objects as furrow.Object (which gives
// zero-copy mesh views, mesh_bindings.h).
#include <furrow/graph/node_type.h>
#include <furrow/graph/value.h>

#include <pybind11/pybind11.h>

#include <string>

namespace furrow::python {

namespace py = pybind11;

py::object valueToPython(const graph::Value& value);

// `where` prefixes error messages ("plug 'pose.joints'").
graph::Value valueFromPython(py::handle object, const graph::PlugSpec& spec, const std::string& where);

py::object jsonToPython(const graph::Json& json);
// Accepts None, bool, int, float (finite), str, dict with str keys, list, tuple, numpy arrays and
// scalars. Throws GraphError naming the JSON path of the offending element (where + "[2].a0").
graph::Json jsonFromPython(py::handle object, const std::string& where);

}  // namespace furrow::python
